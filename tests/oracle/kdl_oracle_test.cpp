// The generated kernels of a fixed-base chain against Orocos KDL, with the KDL chain built
// here from the same model IR (not from KDL's URDF parser): mass matrix, Coriolis and
// gravity torques (ChainDynParam), the tip frame's pose (ChainFkSolverPos_recursive) and
// Jacobian (ChainJntToJacSolver), at seeded random configurations and velocities.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "ergolift/testing/rbd_checks.hpp"
#include "kdl_chain_reference.hpp"
#include "oracle_arm.hpp"

namespace {

namespace check = ergolift::testing;
using ergolift::codegen::ModelIR;
using ergolift::oracle::KdlChainReference;
using ergolift::oracle::KdlSegmentSpec;

std::array<double, 3> arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::array<double, 16> arr(const Eigen::Isometry3d& X) {
  std::array<double, 16> a;
  Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(a.data()) = X.matrix();
  return a;
}

// The IR's bodies 1..n as KDL segments, then a fixed segment to `tip_frame`. Segment b's
// joint rotates about the line through p_PB0 along R_PB0 a (both in the parent frame), and
// its tip is X_PB0, so that its pose is X_PB0 Rot(a, s), as in the IR. The inertia is in
// the segment's tip frame, i.e. the body frame.
KdlChainReference chain_from_ir(const ModelIR& ir, int tip_frame) {
  std::vector<KdlSegmentSpec> segments;
  for (std::size_t b = 1; b < ir.bodies.size(); ++b) {
    const auto& body = ir.bodies[b];
    if (body.parent != static_cast<int>(b) - 1) throw std::runtime_error("IR is not a chain");
    KdlSegmentSpec s;
    s.name = body.name;
    s.revolute = body.joint_type == ergolift::rbd::JointType::revolute;
    s.joint_origin = arr(Eigen::Vector3d(body.X_PB0.translation()));
    s.joint_axis = arr(Eigen::Vector3d(body.X_PB0.linear() * body.axis));
    s.X_tip = arr(body.X_PB0);
    s.mass = body.inertia.mass;
    s.p_BC = arr(body.inertia.p_BC);
    const Eigen::Matrix3d& I = body.inertia.I_C;
    s.I_C = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
    segments.push_back(s);
  }
  const auto& f = ir.frames[tip_frame];
  if (f.body != static_cast<int>(ir.bodies.size()) - 1) {
    throw std::runtime_error("tip frame is not on the last body");
  }
  return KdlChainReference(segments, arr(f.X_BF), arr(ir.gravity));
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).norm() / std::max(ref.norm(), 1e-12);
}

TEST(KdlOracle, ChainDynamicsAndTipKinematicsMatchKdl) {
  using K = Arm;
  using Model = K::Model;
  static_assert(!Model::floating_base);
  const ModelIR& ir = ergolift::oracle::scenario_ir(K::scenario, K::agent);
  const int tip = ir.find_frame("r_hand");
  ASSERT_GE(tip, 0);
  const KdlChainReference kdl = chain_from_ir(ir, tip);
  std::mt19937 rng(31);
  double worst_M = 0, worst_C = 0, worst_g = 0, worst_h = 0, worst_J = 0, worst_X = 0;
  for (int trial = 0; trial < 200; ++trial) {
    auto q = check::random_configuration<Model>(rng, 2.0);
    q.p_IB.setZero();  // the KDL chain's base is the inertial frame
    q.R_IB.setIdentity();
    const auto nu = check::random_velocity<Model>(rng, 2.0);
    K::Workspace ws;
    K::forward_kinematics(q, ws);
    K::MassMatrix M;
    K::Velocity h, g;
    K::mass_matrix(ws, M);
    K::bias_forces(ws, nu, h);
    K::gravity_torques(ws, g);
    K::FrameJacobian J;
    K::frame_jacobian(ws, tip, J);

    const std::vector<double> qv(q.s.data(), q.s.data() + Model::nv);
    const std::vector<double> qdv(nu.data(), nu.data() + Model::nv);
    const ergolift::oracle::KdlResults r = kdl.compute(qv, qdv);
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::MatrixXd M_kdl = Eigen::Map<const RowMajor>(r.M.data(), Model::nv, Model::nv);
    const Eigen::MatrixXd J_kdl = Eigen::Map<const RowMajor>(r.J.data(), 6, Model::nv);
    const Eigen::VectorXd C_kdl = Eigen::Map<const Eigen::VectorXd>(r.coriolis.data(), Model::nv);
    const Eigen::VectorXd g_kdl = Eigen::Map<const Eigen::VectorXd>(r.gravity.data(), Model::nv);
    const Eigen::Matrix4d X_kdl = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(r.X_tip.data());

    worst_M = std::max(worst_M, rel(M, M_kdl));
    worst_g = std::max(worst_g, rel(g, g_kdl));
    worst_C = std::max(worst_C, rel(h - g, C_kdl));
    worst_h = std::max(worst_h, rel(h, C_kdl + g_kdl));
    worst_J = std::max(worst_J, rel(J, J_kdl));
    worst_X = std::max(worst_X, (K::frame_pose(ws, tip).matrix() - X_kdl).norm());
  }
  EXPECT_LT(worst_M, 1e-9);
  EXPECT_LT(worst_g, 1e-9);
  EXPECT_LT(worst_C, 1e-9);
  EXPECT_LT(worst_h, 1e-9);
  EXPECT_LT(worst_J, 1e-9);
  EXPECT_LT(worst_X, 1e-12);
  std::printf("  max relative errors vs KDL: M %.3g, C(q,ν)ν %.3g, g %.3g, h %.3g, J %.3g; "
              "tip pose %.3g\n",
              worst_M, worst_C, worst_g, worst_h, worst_J, worst_X);
}

}  // namespace
