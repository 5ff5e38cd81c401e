// A single free rigid body: the algorithms against the Newton-Euler equations written out.
#include <random>

#include <gtest/gtest.h>

#include "ergolift/rbd/algorithms.hpp"
#include "ergolift/spatial/axis_angle.hpp"
#include "ergolift/spatial/skew.hpp"
#include "test_models.hpp"

namespace rbd = ergolift::rbd;
using Box = rbd::test_models::FreeBox;
using ergolift::spatial::skew;

namespace {

struct BoxState {
  rbd::Configuration<Box> q;
  rbd::Velocity<Box> nu;
  rbd::Workspace<Box> ws;
  Eigen::Vector3d r;  // p_C - p_B
  Eigen::Matrix3d I_C;
  BoxState() {
    q.p_IB = Eigen::Vector3d(0.4, -1.0, 0.8);
    q.R_IB = ergolift::spatial::rotation_exp(Eigen::Vector3d(0.5, -0.3, 1.1));
    nu << 0.3, -0.5, 0.2, 1.1, -0.7, 0.4;
    rbd::forward_kinematics(q, ws);
    r = q.R_IB * Eigen::Vector3d(0.05, -0.02, 0.1);
    Eigen::Matrix3d Ib;
    Ib << 0.06, 0.004, -0.003, 0.004, 0.08, 0.002, -0.003, 0.002, 0.05;
    I_C = q.R_IB * Ib * q.R_IB.transpose();
  }
};

}  // namespace

TEST(FreeBody, MassMatrixIsSpatialInertiaAtBaseOrigin) {
  BoxState s;
  rbd::MassMatrix<Box> M;
  rbd::mass_matrix(s.ws, M);
  const double m = 4.0;
  Eigen::Matrix<double, 6, 6> M_ref;
  M_ref << m * Eigen::Matrix3d::Identity(), -m * skew(s.r),
           m * skew(s.r), s.I_C - m * skew(s.r) * skew(s.r);
  EXPECT_LT((M - M_ref).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(FreeBody, BiasForcesAreNewtonEuler) {
  BoxState s;
  const double m = 4.0;
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const Eigen::Vector3d w = s.nu.tail<3>();
  // With constant v_B and omega the centre of mass accelerates by omega x (omega x r).
  const Eigen::Vector3d f = m * (w.cross(w.cross(s.r)) - g);
  const Eigen::Vector3d n_C = w.cross(s.I_C * w);
  rbd::Velocity<Box> h, g_q;
  rbd::bias_forces(s.ws, s.nu, h);
  EXPECT_LT((h.head<3>() - f).norm(), 1e-12);
  EXPECT_LT((h.tail<3>() - (n_C + s.r.cross(f))).norm(), 1e-12);
  rbd::gravity_torques(s.ws, g_q);
  EXPECT_LT((g_q.head<3>() + m * g).norm(), 1e-12);
  EXPECT_LT((g_q.tail<3>() + s.r.cross(m * g)).norm(), 1e-12);
}

TEST(FreeBody, ForwardDynamicsGivesNewtonEulerAccelerations) {
  // Applied wrench [f; tau about B] plus gravity: m a_C = f + m g, I alpha + w x I w = tau_C.
  BoxState s;
  rbd::MassMatrix<Box> M;
  rbd::Velocity<Box> h, wrench;
  rbd::mass_matrix(s.ws, M);
  rbd::bias_forces(s.ws, s.nu, h);
  wrench << 1.0, -2.0, 30.0, 0.3, 0.1, -0.2;
  const rbd::Velocity<Box> nu_dot = M.ldlt().solve(wrench - h);
  const Eigen::Vector3d w = s.nu.tail<3>(), alpha = nu_dot.tail<3>();
  const Eigen::Vector3d a_C = nu_dot.head<3>() + alpha.cross(s.r) + w.cross(w.cross(s.r));
  const Eigen::Vector3d tau_C = wrench.tail<3>() - s.r.cross(wrench.head<3>());
  EXPECT_LT((4.0 * a_C - (wrench.head<3>() + 4.0 * Eigen::Vector3d(0, 0, -9.81))).norm(), 1e-11);
  EXPECT_LT((s.I_C * alpha + w.cross(s.I_C * w) - tau_C).norm(), 1e-11);
}

TEST(FreeBody, CentroidalMomentumAndCenterOfMass) {
  BoxState s;
  EXPECT_LT((rbd::center_of_mass(s.ws) - (s.q.p_IB + s.r)).norm(), 1e-15);
  const Eigen::Vector3d w = s.nu.tail<3>();
  const rbd::Vector6 h_G = rbd::centroidal_momentum(s.ws, s.nu);
  EXPECT_LT((h_G.head<3>() - 4.0 * (s.nu.head<3>() + w.cross(s.r))).norm(), 1e-14);
  EXPECT_LT((h_G.tail<3>() - s.I_C * w).norm(), 1e-14);
  rbd::CentroidalMatrix<Box> A_G;
  rbd::centroidal_momentum_matrix(s.ws, A_G);
  EXPECT_LT((A_G * s.nu - h_G).norm(), 1e-14);
}

TEST(FreeBody, FrameJacobianAndJdotNu) {
  BoxState s;
  rbd::FrameJacobian<Box> J;
  rbd::frame_jacobian(s.ws, 1, J);
  const Eigen::Vector3d r_F = s.q.R_IB * Eigen::Vector3d(0.2, 0.15, -0.1);
  Eigen::Matrix<double, 6, 6> J_ref;
  J_ref << Eigen::Matrix3d::Identity(), -skew(r_F), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Identity();
  EXPECT_LT((J - J_ref).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::Vector3d w = s.nu.tail<3>();
  const rbd::Vector6 a = rbd::frame_jdot_nu(s.ws, s.nu, 1);
  EXPECT_LT((a.head<3>() - w.cross(w.cross(r_F))).norm(), 1e-14);
  EXPECT_LT(a.tail<3>().norm(), 1e-15);
  const Eigen::Isometry3d T = rbd::frame_pose(s.ws, 1);
  EXPECT_LT((T.translation() - (s.q.p_IB + r_F)).norm(), 1e-15);
}
