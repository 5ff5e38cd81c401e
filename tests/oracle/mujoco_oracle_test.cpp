// The generated kernels of one scenario (robot, human, object) against independent
// computations, at seeded random configurations and velocities:
//   - MuJoCo 2.2.2 on a model built from the same IR (host/sim/mjcf): mass matrix, bias
//     forces, gravity forces, centre of mass, frame poses, frame Jacobians, J̇ν and
//     centroidal momentum, after converting MuJoCo's free-joint velocity (see
//     ergolift/sim/mujoco_model.hpp);
//   - finite differences of forward kinematics and the structure of the dynamics
//     (tests/support_rbd: Jacobians, J̇ν, M = Σ Jᵀ diag(m, I) J, M symmetric positive
//     definite, h by virtual power, energy balance νᵀ(h − g) = ½ νᵀ Ṁ ν, g = ∇V);
//   - urdfdom: every frame that is a URDF link against the URDF's joint transforms
//     composed here from the base link.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>

#include "ergolift/sim/mjcf_builder.hpp"
#include "ergolift/sim/mujoco_model.hpp"
#include "ergolift/testing/rbd_checks.hpp"
#include "oracle_scenario.hpp"

namespace {

namespace check = ergolift::testing;
using ergolift::codegen::ModelIR;
using namespace ergolift::sim;

constexpr int kTrials = 200;

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).norm() / std::max(ref.norm(), 1e-12);
}

// Largest errors seen, printed at the end of each test for the record.
struct Worst {
  std::map<std::string, double> e;
  void operator()(const std::string& k, double v) { e[k] = std::max(e[k], v); }
  void print(const char* agent) const {
    for (const auto& [k, v] : e) std::printf("  [%s] max %-26s %.3g\n", agent, k.c_str(), v);
  }
};

template <class K>
class Oracle : public testing::Test {
 protected:
  using Model = typename K::Model;
  const ModelIR& ir() { return ergolift::oracle::scenario_ir(K::scenario, K::agent); }
};

using Agents = testing::Types<Robot, Human, Object>;
TYPED_TEST_SUITE(Oracle, Agents);

TYPED_TEST(Oracle, SizesMatchTheIr) {
  using Model = typename TypeParam::Model;
  const ModelIR& ir = this->ir();
  EXPECT_EQ(Model::n_bodies, static_cast<int>(ir.bodies.size()));
  EXPECT_EQ(Model::nv, ir.nv());
  EXPECT_EQ(Model::n_frames, static_cast<int>(ir.frames.size()));
  for (int f = 0; f < Model::n_frames; ++f) EXPECT_EQ(Model::frame_names[f], ir.frames[f].name);
}

TYPED_TEST(Oracle, DynamicsAndKinematicsMatchMujoco) {
  using K = TypeParam;
  using Model = typename K::Model;
  const ModelIR& ir = this->ir();
  const MjcfDocument doc = build_mjcf({&ir});
  const MjModelPtr m = load_mjcf(doc.xml);
  const MjDataPtr d(mj_makeData(m.get()));
  const MujocoAgentIndex a = index_agent(m.get(), doc.agents[0]);
  ASSERT_EQ(m->nv, Model::nv);

  std::mt19937 rng(20260613);
  Worst worst;
  for (int trial = 0; trial < kTrials; ++trial) {
    const auto q = check::random_configuration<Model>(rng);
    const auto nu = check::random_velocity<Model>(rng, 2.0);
    typename K::Workspace ws;
    K::forward_kinematics(q, ws);
    typename K::MassMatrix M;
    typename K::Velocity h, g;
    K::mass_matrix(ws, M);
    K::bias_forces(ws, nu, h);
    K::gravity_torques(ws, g);
    const Eigen::Vector3d com = K::center_of_mass(ws);
    const typename K::Vector6 hG = K::centroidal_momentum(ws, nu);

    write_qpos(a, q.p_IB, q.R_IB, q.s, d->qpos);
    write_qvel(a, q.R_IB, nu, d->qvel);
    mj_fwdPosition(m.get(), d.get());
    mj_fwdVelocity(m.get(), d.get());
    mj_subtreeVel(m.get(), d.get());
    const Eigen::MatrixXd T = mixed_to_mujoco_velocity(m.get(), a, q.R_IB);
    const Eigen::MatrixXd M_mj = T.transpose() * dense_mass_matrix(m.get(), d.get()) * T;
    const Eigen::VectorXd h_mj = T.transpose() * Eigen::Map<Eigen::VectorXd>(d->qfrc_bias, m->nv);
    worst("M (relative)", rel(M, M_mj));
    worst("h (relative)", rel(h, h_mj));
    EXPECT_LT(rel(M, M_mj), 1e-9) << "trial " << trial;
    EXPECT_LT(rel(h, h_mj), 1e-9) << "trial " << trial;

    const int root = a.root_body;
    const Eigen::Vector3d com_mj(d->subtree_com + 3 * root);
    const double scale = 1.0 + com_mj.norm();
    worst("CoM (m)", (com - com_mj).norm());
    EXPECT_LT((com - com_mj).norm(), 1e-12 * scale);
    // Centroidal momentum: subtree linear velocity times mass, angular momentum about G.
    Eigen::Matrix<double, 6, 1> hG_mj;
    hG_mj.head<3>() = m->body_subtreemass[root] * Eigen::Vector3d(d->subtree_linvel + 3 * root);
    hG_mj.tail<3>() = Eigen::Vector3d(d->subtree_angmom + 3 * root);
    worst("centroidal momentum (rel)", rel(hG, hG_mj));
    EXPECT_LT(rel(hG, hG_mj), 1e-9);

    // Frames: poses for all, Jacobians and J̇ν where MuJoCo has a site.
    Eigen::MatrixXd jac(6, m->nv);
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, m->nv), jacr(3, m->nv);
    std::vector<Eigen::Matrix<double, 6, 1>> acc(Model::n_frames);
    {
      // J̇ν: MuJoCo's frame acceleration at zero generalized acceleration (ν̇ = 0 is
      // ν̇_mj = 0, as Ṫν = 0). MuJoCo carries gravity as an acceleration of the world
      // (cacc[world] = −g), so its linear acceleration is J̇_v ν − g.
      mju_zero(d->qacc, m->nv);
      mj_rnePostConstraint(m.get(), d.get());
      for (int f = 0; f < Model::n_frames; ++f) {
        if (a.site[f] < 0) continue;
        mjtNum res[6];
        mj_objectAcceleration(m.get(), d.get(), mjOBJ_SITE, a.site[f], res, 0);
        acc[f] << res[3] + ir.gravity.x(), res[4] + ir.gravity.y(), res[5] + ir.gravity.z(),
            res[0], res[1], res[2];
      }
    }
    for (int f = 0; f < Model::n_frames; ++f) {
      const Eigen::Isometry3d X = K::frame_pose(ws, f);
      Eigen::Isometry3d X_mj;
      if (a.site[f] >= 0) {
        X_mj = site_pose(d.get(), a.site[f]);
      } else {
        X_mj = body_pose(ir, d.get(), a, ir.frames[f].body) * ir.frames[f].X_BF;
      }
      const double e_pose = (X.matrix() - X_mj.matrix()).norm();
      worst("frame pose (abs)", e_pose);
      EXPECT_LT(e_pose, 1e-12 * (1.0 + X_mj.translation().norm())) << Model::frame_names[f];
      if (a.site[f] < 0) continue;
      typename K::FrameJacobian J;
      K::frame_jacobian(ws, f, J);
      mj_jacSite(m.get(), d.get(), jacp.data(), jacr.data(), a.site[f]);
      jac.topRows<3>() = jacp;
      jac.bottomRows<3>() = jacr;
      const Eigen::MatrixXd J_mj = jac * T;
      worst("frame Jacobian (rel)", rel(J, J_mj));
      EXPECT_LT(rel(J, J_mj), 1e-9) << Model::frame_names[f];
      const typename K::Vector6 Jdnu = K::frame_jdot_nu(ws, nu, f);
      const double e_acc = (Jdnu - acc[f]).norm() / std::max(1.0, acc[f].norm());
      worst("J̇ν (rel to max(1,|J̇ν|))", e_acc);
      EXPECT_LT(e_acc, 1e-9) << Model::frame_names[f];
    }

    // Gravity forces: MuJoCo's bias at zero velocity.
    mju_zero(d->qvel, m->nv);
    mj_comVel(m.get(), d.get());
    Eigen::VectorXd g_raw(m->nv);
    mj_rne(m.get(), d.get(), 0, g_raw.data());
    const Eigen::VectorXd g_mj = T.transpose() * g_raw;
    worst("g (relative)", rel(g, g_mj));
    EXPECT_LT(rel(g, g_mj), 1e-9);
  }
  worst.print(K::agent);
}

TYPED_TEST(Oracle, KinematicsMatchFiniteDifferences) {
  using K = TypeParam;
  using Model = typename K::Model;
  std::mt19937 rng(7);
  Worst worst;
  for (int trial = 0; trial < 5; ++trial) {
    const auto q = check::random_configuration<Model>(rng);
    const auto nu = check::random_velocity<Model>(rng);
    worst("forward kinematics (abs)", check::forward_kinematics_error(q));
    EXPECT_LT(check::forward_kinematics_error(q), 1e-13);
    for (int f = 0; f < Model::n_frames; ++f) {
      const double eJ = check::frame_jacobian_error(q, f);
      const double eA = check::frame_jdot_nu_error(q, nu, f);
      worst("Jacobian vs FD (abs)", eJ);
      worst("J̇ν vs FD (abs)", eA);
      EXPECT_LT(eJ, 1e-7) << Model::frame_names[f];
      EXPECT_LT(eA, 1e-5) << Model::frame_names[f];
    }
  }
  worst.print(K::agent);
}

TYPED_TEST(Oracle, DynamicsHaveTheirStructure) {
  using K = TypeParam;
  using Model = typename K::Model;
  std::mt19937 rng(8);
  Worst worst;
  // Absolute tolerances scaled to the model: M ~ m L², h ~ m g L.
  const double mass = Model::total_mass;
  double min_lambda = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 5; ++trial) {
    const auto q = check::random_configuration<Model>(rng);
    const auto nu = check::random_velocity<Model>(rng);
    const double eM = check::mass_matrix_error(q) / mass;
    const double lambda = check::mass_matrix_min_eigenvalue(q);
    const double eh = check::bias_forces_error(q, nu) / mass;
    const double eq = check::bias_forces_quadratic_error(q, nu) / mass;
    const double eE = check::energy_balance_error(q, nu) / mass;
    const double eg = check::gravity_torques_error(q) / mass;
    const double eG = check::centroidal_momentum_error(q, nu) / mass;
    bool factored = false;
    const double eL = check::tree_cholesky_error(q, factored);
    worst("M vs Σ JᵀIJ (abs/kg)", eM);
    worst("M = LᵀL on the tree (rel)", eL);
    min_lambda = std::min(min_lambda, lambda);
    worst("h vs virtual power (abs/kg)", eh);
    worst("h quadratic in ν (abs/kg)", eq);
    worst("energy balance (abs/kg)", eE);
    worst("g vs ∇V (abs/kg)", eg);
    worst("centroidal vs FD (abs/kg)", eG);
    EXPECT_LT(eM, 1e-8);
    EXPECT_GT(lambda, 0.0);
    EXPECT_LT(eh, 1e-6);
    EXPECT_LT(eq, 1e-11);
    EXPECT_LT(eE, 1e-8);
    EXPECT_LT(eg, 1e-8);
    EXPECT_LT(eG, 1e-8);
    EXPECT_LT(eL, 1e-9);
    EXPECT_TRUE(factored);
  }
  worst.print(K::agent);
  std::printf("  [%s] min eigenvalue of M         %.3g\n", K::agent, min_lambda);
}

// One agent's generated M, h and frame Jacobians at a random state, written into MuJoCo's
// state of a model with several agents.
template <class K>
struct AgentState {
  using Kernels = K;
  using Model = typename K::Model;
  typename K::Configuration q;
  typename K::Velocity nu, h;
  typename K::Workspace ws;
  typename K::MassMatrix M;
  MujocoAgentIndex a;

  AgentState(std::mt19937& rng, const MujocoAgentIndex& index, mjData* d) : a(index) {
    q = check::random_configuration<Model>(rng);
    nu = check::random_velocity<Model>(rng, 2.0);
    K::forward_kinematics(q, ws);
    K::mass_matrix(ws, M);
    K::bias_forces(ws, nu, h);
    write_qpos(a, q.p_IB, q.R_IB, q.s, d->qpos);
    write_qvel(a, q.R_IB, nu, d->qvel);
  }
  Eigen::MatrixXd T(const mjModel* m) const { return mixed_to_mujoco_velocity(m, a, q.R_IB); }
};

// The coupled world (robot, human and box in one MuJoCo model, as the simulator builds
// it): M and h are block diagonal with the agents' generated blocks, and every frame's
// Jacobian has the agent's generated Jacobian in its columns and zeros elsewhere.
TEST(CoupledOracle, OneMujocoModelOfAllAgentsHasTheGeneratedBlocks) {
  const ModelIR& ir_r = ergolift::oracle::scenario_ir(Robot::scenario, Robot::agent);
  const ModelIR& ir_h = ergolift::oracle::scenario_ir(Human::scenario, Human::agent);
  const ModelIR& ir_o = ergolift::oracle::scenario_ir(Object::scenario, Object::agent);
  MjcfOptions options;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(1.0, 0.5, 0.2);
  options.base_poses = {Eigen::Isometry3d::Identity(), X, X.inverse()};
  const MjcfDocument doc = build_mjcf({&ir_r, &ir_h, &ir_o}, options);
  const MjModelPtr m = load_mjcf(doc.xml);
  const MjDataPtr d(mj_makeData(m.get()));
  const int nv = Robot::Model::nv + Human::Model::nv + Object::Model::nv;
  ASSERT_EQ(m->nv, nv);
  std::mt19937 rng(5);
  double worst_M = 0, worst_h = 0, worst_J = 0;
  for (int trial = 0; trial < 20; ++trial) {
    AgentState<Robot> r(rng, index_agent(m.get(), doc.agents[0]), d.get());
    AgentState<Human> h(rng, index_agent(m.get(), doc.agents[1]), d.get());
    AgentState<Object> o(rng, index_agent(m.get(), doc.agents[2]), d.get());
    mj_fwdPosition(m.get(), d.get());
    mj_fwdVelocity(m.get(), d.get());
    Eigen::MatrixXd T(m->nv, nv);
    T << r.T(m.get()), h.T(m.get()), o.T(m.get());
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nv, nv);
    Eigen::VectorXd hh(nv);
    const int nr = Robot::Model::nv, nh = Human::Model::nv, no = Object::Model::nv;
    M.block(0, 0, nr, nr) = r.M;
    M.block(nr, nr, nh, nh) = h.M;
    M.block(nr + nh, nr + nh, no, no) = o.M;
    hh << r.h, h.h, o.h;
    worst_M = std::max(worst_M, rel(T.transpose() * dense_mass_matrix(m.get(), d.get()) * T, M));
    worst_h = std::max(worst_h,
                       rel(T.transpose() * Eigen::Map<Eigen::VectorXd>(d->qfrc_bias, m->nv), hh));
    // Jacobians of every frame with a site, in the coupled velocity.
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, m->nv), jacr(3, m->nv);
    auto check_frames = [&](auto& agent, int offset) {
      using K = typename std::remove_reference_t<decltype(agent)>::Kernels;
      for (int f = 0; f < K::Model::n_frames; ++f) {
        if (agent.a.site[f] < 0) continue;
        typename K::FrameJacobian J;
        K::frame_jacobian(agent.ws, f, J);
        Eigen::MatrixXd J_all = Eigen::MatrixXd::Zero(6, nv);
        J_all.block(0, offset, 6, K::Model::nv) = J;
        mj_jacSite(m.get(), d.get(), jacp.data(), jacr.data(), agent.a.site[f]);
        Eigen::MatrixXd J_mj(6, m->nv);
        J_mj << jacp, jacr;
        worst_J = std::max(worst_J, rel(J_mj * T, J_all));
      }
    };
    check_frames(r, 0);
    check_frames(h, nr);
    check_frames(o, nr + nh);
  }
  EXPECT_LT(worst_M, 1e-9);
  EXPECT_LT(worst_h, 1e-9);
  EXPECT_LT(worst_J, 1e-9);
  std::printf("  coupled: max relative errors M %.3g, h %.3g, frame Jacobians %.3g\n", worst_M,
              worst_h, worst_J);
}

// A URDF joint's transform at value s (fixed joints: s is ignored).
Eigen::Isometry3d urdf_joint_transform(const urdf::Joint& j, double s) {
  const auto& o = j.parent_to_joint_origin_transform;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(o.position.x, o.position.y, o.position.z);
  X.linear() = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  const Eigen::Vector3d axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized();
  Eigen::Isometry3d J = Eigen::Isometry3d::Identity();
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
    J.linear() = Eigen::AngleAxisd(s, axis).toRotationMatrix();
  } else if (j.type == urdf::Joint::PRISMATIC) {
    J.translation() = s * axis;
  }
  return X * J;
}

TYPED_TEST(Oracle, FramePosesMatchUrdfTransforms) {
  using K = TypeParam;
  using Model = typename K::Model;
  const ModelIR& ir = this->ir();
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(ir.urdf_path);
  ASSERT_TRUE(urdf) << ir.urdf_path;
  std::mt19937 rng(9);
  Worst worst;
  int compared = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const auto q = check::random_configuration<Model>(rng);
    typename K::Workspace ws;
    K::forward_kinematics(q, ws);
    auto value = [&](const std::string& joint) {
      const int b = ir.find_joint(joint);
      if (b > 0) return q.s[b - 1];
      for (const auto& hj : ir.held_joints)
        if (hj.name == joint) return hj.value;
      return 0.0;
    };
    // Pose of a link in the URDF root frame, composed joint by joint.
    auto X_root = [&](const std::string& link) {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      for (auto l = urdf->getLink(link); l && l->parent_joint; l = l->getParent()) {
        X = urdf_joint_transform(*l->parent_joint, value(l->parent_joint->name)) * X;
      }
      return X;
    };
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    if (Model::floating_base) {
      X_IB.linear() = q.R_IB;
      X_IB.translation() = q.p_IB;
    }
    const Eigen::Isometry3d X_base_root = X_root(ir.base_link).inverse();
    for (int f = 0; f < Model::n_frames; ++f) {
      if (!urdf->getLink(ir.frames[f].name)) continue;  // a scenario-defined frame
      const Eigen::Isometry3d X_ref = X_IB * X_base_root * X_root(ir.frames[f].name);
      const double e = (K::frame_pose(ws, f).matrix() - X_ref.matrix()).norm();
      worst("frame pose vs URDF (abs)", e);
      EXPECT_LT(e, 1e-12 * (1.0 + X_ref.translation().norm())) << ir.frames[f].name;
      ++compared;
    }
  }
  EXPECT_GT(compared, 0);
  worst.print(K::agent);
}

}  // namespace
