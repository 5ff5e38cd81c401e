// The MJCF builder on hand-made model IRs, against values computed here by hand: a double
// pendulum in closed form, and a tree with offsets, a prismatic joint and a massless link
// against a Jacobian sum  M = Σ m J_vᵀ J_v + J_ωᵀ I_W J_ω  written independently of MuJoCo.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>

#include "ergolift/sim/mjcf_builder.hpp"
#include "ergolift/sim/mujoco_model.hpp"

namespace {

using ergolift::codegen::Body;
using ergolift::codegen::ModelIR;
using ergolift::rbd::JointType;
using namespace ergolift::sim;

Eigen::Isometry3d make_pose(const Eigen::Vector3d& p, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = p;
  return X;
}

Body make_body(const std::string& name, int parent, JointType type, Eigen::Vector3d axis,
               const Eigen::Isometry3d& X_PB0, double mass, Eigen::Vector3d p_BC,
               Eigen::Matrix3d I_C) {
  Body b;
  b.name = name;
  b.parent = parent;
  b.joint_type = type;
  b.joint_name = parent < 0 ? "" : name + "_joint";
  b.axis = axis.normalized();
  b.X_PB0 = X_PB0;
  b.inertia.mass = mass;
  b.inertia.p_BC = p_BC;
  b.inertia.I_C = I_C;
  return b;
}

// The inertia about the CoM of a solid box of mass m and sides a, b, c, rotated by rpy.
Eigen::Matrix3d box(double m, double a, double b, double c, Eigen::Vector3d rpy) {
  const Eigen::Vector3d d(b * b + c * c, a * a + c * c, a * a + b * b);
  const Eigen::Matrix3d R = make_pose(Eigen::Vector3d::Zero(), rpy).linear();
  return R * (m / 12.0 * d).asDiagonal() * R.transpose();
}

// Hand-written reference: kinematics and M, g of an IR by Jacobian sums.
struct HandModel {
  const ModelIR& ir;
  std::vector<Eigen::Isometry3d> X_WB;  // body poses

  void kinematics(const Eigen::Isometry3d& X_WBase, const Eigen::VectorXd& s) {
    X_WB.assign(ir.bodies.size(), X_WBase);
    for (std::size_t b = 1; b < ir.bodies.size(); ++b) {
      const Body& body = ir.bodies[b];
      Eigen::Isometry3d J = Eigen::Isometry3d::Identity();
      if (body.joint_type == JointType::revolute) {
        J.linear() = Eigen::AngleAxisd(s[b - 1], body.axis).toRotationMatrix();
      } else {
        J.translation() = s[b - 1] * body.axis;
      }
      X_WB[b] = X_WB[body.parent] * body.X_PB0 * J;
    }
  }
  bool ancestor_or_self(int j, int k) const {
    for (int b = k; b >= 0; b = ir.bodies[b].parent)
      if (b == j) return true;
    return false;
  }
  // Jacobian of the CoM point of body k (rows: linear, angular), mixed representation.
  Eigen::MatrixXd com_jacobian(int k) const {
    const int off = ir.floating_base ? 6 : 0;
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, ir.nv());
    const Eigen::Vector3d c = X_WB[k] * ir.bodies[k].inertia.p_BC;
    if (ir.floating_base) {
      const Eigen::Vector3d r = c - X_WB[0].translation();
      J.block<3, 3>(0, 0).setIdentity();
      J.block<3, 3>(0, 3) << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
      J.block<3, 3>(3, 3).setIdentity();
    }
    for (int j = 1; j < static_cast<int>(ir.bodies.size()); ++j) {
      if (!ancestor_or_self(j, k)) continue;
      const Eigen::Vector3d z = X_WB[j].linear() * ir.bodies[j].axis;
      if (ir.bodies[j].joint_type == JointType::revolute) {
        J.block<3, 1>(0, off + j - 1) = z.cross(c - X_WB[j].translation());
        J.block<3, 1>(3, off + j - 1) = z;
      } else {
        J.block<3, 1>(0, off + j - 1) = z;
      }
    }
    return J;
  }
  Eigen::MatrixXd mass_matrix() const {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(ir.nv(), ir.nv());
    for (std::size_t k = 0; k < ir.bodies.size(); ++k) {
      const auto J = com_jacobian(static_cast<int>(k));
      const Eigen::Matrix3d R = X_WB[k].linear();
      const auto& in = ir.bodies[k].inertia;
      M += in.mass * J.topRows<3>().transpose() * J.topRows<3>() +
           J.bottomRows<3>().transpose() * (R * in.I_C * R.transpose()) * J.bottomRows<3>();
    }
    return M;
  }
  Eigen::VectorXd gravity_forces() const {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(ir.nv());
    for (std::size_t k = 0; k < ir.bodies.size(); ++k) {
      g -= ir.bodies[k].inertia.mass * com_jacobian(static_cast<int>(k)).topRows<3>().transpose() *
           ir.gravity;
    }
    return g;
  }
  Eigen::Vector3d com() const {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double m = 0;
    for (std::size_t k = 0; k < ir.bodies.size(); ++k) {
      c += ir.bodies[k].inertia.mass * (X_WB[k] * ir.bodies[k].inertia.p_BC);
      m += ir.bodies[k].inertia.mass;
    }
    return c / m;
  }
};

// A tree with offsets: base -> a (revolute) -> {b (revolute), c (prismatic) -> d (massless,
// revolute) -> e (revolute)}, with frames on b and e.
ModelIR tree(bool floating) {
  ModelIR ir;
  ir.name = "tree";
  ir.floating_base = floating;
  ir.gravity = Eigen::Vector3d(0.3, -0.2, -9.81);
  ir.bodies.push_back(make_body("base", -1, JointType::base, Eigen::Vector3d::UnitZ(),
                                Eigen::Isometry3d::Identity(), 3.0, {0.01, 0.02, -0.03},
                                box(3.0, 0.3, 0.2, 0.4, {0.1, 0.2, 0.3})));
  ir.bodies.push_back(make_body("a", 0, JointType::revolute, {0.2, 0.3, 1.0},
                                make_pose({0.1, 0.2, 0.3}, {0.3, -0.2, 0.5}), 1.5,
                                {0.05, -0.01, 0.1}, box(1.5, 0.1, 0.3, 0.05, {-0.4, 0.2, 0.1})));
  ir.bodies.push_back(make_body("b", 1, JointType::revolute, {1.0, -0.4, 0.1},
                                make_pose({0.0, 0.3, 0.1}, {-0.7, 0.1, 0.2}), 0.8,
                                {0.0, 0.1, 0.02}, box(0.8, 0.2, 0.1, 0.1, {0.0, 0.7, 0.0})));
  ir.bodies.push_back(make_body("c", 1, JointType::prismatic, {0.0, 1.0, 0.5},
                                make_pose({0.2, -0.1, 0.0}, {0.4, 0.4, -0.3}), 0.6,
                                {0.02, 0.0, -0.05}, box(0.6, 0.05, 0.05, 0.3, {0.3, 0.0, 0.2})));
  ir.bodies.push_back(make_body("d", 3, JointType::revolute, {0.0, 0.0, 1.0},
                                make_pose({0.0, 0.0, 0.15}, {0.0, 0.5, 0.0}), 0.0,
                                Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()));
  ir.bodies.push_back(make_body("e", 4, JointType::revolute, {0.0, 1.0, 0.0},
                                make_pose({0.05, 0.02, 0.1}, {0.2, -0.3, 0.9}), 0.4,
                                {0.03, 0.01, 0.08}, box(0.4, 0.1, 0.15, 0.02, {1.0, -0.5, 0.0})));
  ir.frames.push_back({"b_tip", 2, make_pose({0.0, 0.2, 0.0}, {0.1, 0.2, 0.3})});
  ir.frames.push_back({"e_tip", 5, make_pose({0.1, 0.0, 0.2}, {-0.3, 0.0, 0.6})});
  ir.frames.push_back({"d_frame", 4, make_pose({0.01, 0.02, 0.03}, {0.0, 0.0, 0.1})});
  return ir;
}

struct Loaded {
  MjcfDocument doc;
  MjModelPtr m;
  MjDataPtr d;
  MujocoAgentIndex a;
};

Loaded load(const ModelIR& ir) {
  Loaded l;
  l.doc = build_mjcf({&ir});
  l.m = load_mjcf(l.doc.xml);
  l.d = MjDataPtr(mj_makeData(l.m.get()));
  l.a = index_agent(l.m.get(), l.doc.agents[0]);
  return l;
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

TEST(MjcfBuilder, MasslessLinkSharesTheBodyOfItsChild) {
  const ModelIR ir = tree(false);
  Loaded l = load(ir);
  EXPECT_EQ(l.m->nbody, 1 + 5);  // world, base, a, b, c, d+e
  EXPECT_EQ(l.a.body[4], l.a.body[5]);
  EXPECT_EQ(l.a.site[2], -1);  // d_frame is on the merged massless body
  EXPECT_GE(l.a.site[1], 0);
  EXPECT_EQ(l.m->nv, 5);
}

TEST(MjcfBuilder, DoublePendulumMatchesClosedForm) {
  // Two links swinging about y in the x-z plane, gravity -z; CoM on the link axis.
  const double m1 = 1.3, m2 = 0.7, l1 = 0.5, c1 = 0.2, c2 = 0.3, I1 = 0.02, I2 = 0.01;
  ModelIR ir;
  ir.name = "pendulum";
  ir.floating_base = false;
  ir.bodies.push_back(make_body("world_link", -1, JointType::base, Eigen::Vector3d::UnitZ(),
                                Eigen::Isometry3d::Identity(), 0.0, Eigen::Vector3d::Zero(),
                                Eigen::Matrix3d::Zero()));
  ir.bodies.push_back(make_body("l1", 0, JointType::revolute, Eigen::Vector3d::UnitY(),
                                Eigen::Isometry3d::Identity(), m1, {c1, 0, 0},
                                Eigen::Vector3d(0.015, I1, 0.01).asDiagonal().toDenseMatrix()));
  Eigen::Isometry3d X12 = Eigen::Isometry3d::Identity();
  X12.translation() = Eigen::Vector3d(l1, 0, 0);
  ir.bodies.push_back(make_body("l2", 1, JointType::revolute, Eigen::Vector3d::UnitY(), X12, m2,
                                {c2, 0, 0}, Eigen::Vector3d(0.008, I2, 0.005).asDiagonal().toDenseMatrix()));
  Loaded l = load(ir);
  const double q1 = 0.4, q2 = -0.9, v1 = 1.1, v2 = -0.6, g = 9.81;
  l.d->qpos[l.a.joint_qpos[0]] = q1;
  l.d->qpos[l.a.joint_qpos[1]] = q2;
  l.d->qvel[l.a.joint_dof[0]] = v1;
  l.d->qvel[l.a.joint_dof[1]] = v2;
  mj_fwdPosition(l.m.get(), l.d.get());
  mj_fwdVelocity(l.m.get(), l.d.get());
  const Eigen::MatrixXd M = dense_mass_matrix(l.m.get(), l.d.get());
  Eigen::Matrix2d M_ref;
  M_ref(0, 0) = I1 + I2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * std::cos(q2));
  M_ref(0, 1) = M_ref(1, 0) = I2 + m2 * (c2 * c2 + l1 * c2 * std::cos(q2));
  M_ref(1, 1) = I2 + m2 * c2 * c2;
  EXPECT_LT(rel(M, M_ref), 1e-12);
  // Rotation about +y by q takes +x towards -z: the CoM height is -c sin(q).
  const double k = m2 * l1 * c2 * std::sin(q2);
  Eigen::Vector2d h_ref(-k * (2 * v1 * v2 + v2 * v2), k * v1 * v1);
  h_ref[0] += -(m1 * c1 + m2 * l1) * g * std::cos(q1) - m2 * c2 * g * std::cos(q1 + q2);
  h_ref[1] += -m2 * c2 * g * std::cos(q1 + q2);
  const Eigen::Vector2d h(l.d->qfrc_bias[0], l.d->qfrc_bias[1]);
  EXPECT_LT(rel(h, h_ref), 1e-12) << h.transpose() << " vs " << h_ref.transpose();
}

class TreeTest : public testing::TestWithParam<bool> {};

TEST_P(TreeTest, MassMatrixGravityComAndSitesMatchHandComputation) {
  const ModelIR ir = tree(GetParam());
  Loaded l = load(ir);
  HandModel hand{ir, {}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  double worst_M = 0, worst_g = 0, worst_pose = 0, worst_com = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd s(ir.n_joints());
    for (int j = 0; j < s.size(); ++j) s[j] = u(rng);
    const Eigen::Isometry3d X_WBase =
        ir.floating_base ? make_pose({u(rng), u(rng), u(rng)}, {u(rng), u(rng), 2 * u(rng)})
                         : Eigen::Isometry3d::Identity();
    write_qpos(l.a, X_WBase.translation(), X_WBase.linear(), s, l.d->qpos);
    mju_zero(l.d->qvel, l.m->nv);
    mj_fwdPosition(l.m.get(), l.d.get());
    mj_fwdVelocity(l.m.get(), l.d.get());
    hand.kinematics(X_WBase, s);
    const Eigen::MatrixXd T = mixed_to_mujoco_velocity(l.m.get(), l.a, X_WBase.linear());
    const Eigen::MatrixXd M = T.transpose() * dense_mass_matrix(l.m.get(), l.d.get()) * T;
    const Eigen::VectorXd g =
        T.transpose() * Eigen::Map<const Eigen::VectorXd>(l.d->qfrc_bias, l.m->nv);
    worst_M = std::max(worst_M, rel(M, hand.mass_matrix()));
    worst_g = std::max(worst_g, rel(g, hand.gravity_forces()));
    for (std::size_t b = 0; b < ir.bodies.size(); ++b) {
      const double e = (body_pose(ir, l.d.get(), l.a, static_cast<int>(b)).matrix() -
                        hand.X_WB[b].matrix()).norm();
      if (e > 1e-12 && trial == 0) ADD_FAILURE() << "body " << b << " " << e;
      worst_pose = std::max(worst_pose, e);
    }
    for (std::size_t f = 0; f < ir.frames.size(); ++f) {
      const auto X = hand.X_WB[ir.frames[f].body] * ir.frames[f].X_BF;
      if (l.a.site[f] < 0) continue;
      worst_pose =
          std::max(worst_pose, (site_pose(l.d.get(), l.a.site[f]).matrix() - X.matrix()).norm());
    }
    const Eigen::Vector3d com(l.d->subtree_com + 3 * l.a.root_body);
    worst_com = std::max(worst_com, (com - hand.com()).norm());
  }
  EXPECT_LT(worst_M, 1e-12);
  EXPECT_LT(worst_g, 1e-12);
  EXPECT_LT(worst_pose, 1e-12);
  EXPECT_LT(worst_com, 1e-12);
  std::printf("max errors: M %.3g (relative), g %.3g (relative), poses %.3g, CoM %.3g m\n",
              worst_M, worst_g, worst_pose, worst_com);
}

// The free joint's angular velocity is in the body frame: a pure spin about the inertial
// z axis of a rotated base must give ν_mj angular = R_IBᵀ e_z, and the same kinetic energy.
TEST_P(TreeTest, VelocityConventionKeepsKineticEnergy) {
  const ModelIR ir = tree(GetParam());
  Loaded l = load(ir);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  HandModel hand{ir, {}};
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd s(ir.n_joints()), nu(ir.nv());
    for (int j = 0; j < s.size(); ++j) s[j] = u(rng);
    for (int j = 0; j < nu.size(); ++j) nu[j] = u(rng);
    const Eigen::Isometry3d X = ir.floating_base
                                    ? make_pose({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)})
                                    : Eigen::Isometry3d::Identity();
    write_qpos(l.a, X.translation(), X.linear(), s, l.d->qpos);
    write_qvel(l.a, X.linear(), nu, l.d->qvel);
    mj_fwdPosition(l.m.get(), l.d.get());
    const Eigen::MatrixXd Mmj = dense_mass_matrix(l.m.get(), l.d.get());
    const Eigen::Map<const Eigen::VectorXd> v(l.d->qvel, l.m->nv);
    hand.kinematics(X, s);
    const double T_mj = 0.5 * v.dot(Mmj * v);
    const double T_hand = 0.5 * nu.dot(hand.mass_matrix() * nu);
    EXPECT_NEAR(T_mj, T_hand, 1e-12 * std::max(1.0, T_hand));
    const Eigen::MatrixXd T = mixed_to_mujoco_velocity(l.m.get(), l.a, X.linear());
    EXPECT_LT((T * nu - v).norm(), 1e-15 * std::max(1.0, nu.norm()) * 10);
  }
}

INSTANTIATE_TEST_SUITE_P(FixedAndFloating, TreeTest, testing::Values(false, true),
                         [](const auto& info) { return info.param ? "floating" : "fixed"; });

// MuJoCo keeps an inertia as principal moments and axes (body_inertia, body_iquat); the
// builder gives it those, so the compiled inertia is the IR's to rounding.
TEST(MjcfBuilder, CompiledInertiaIsTheIrsToRounding) {
  const ModelIR ir = tree(true);
  Loaded l = load(ir);
  double worst = 0, worst_c = 0, worst_m = 0;
  for (std::size_t b = 0; b < ir.bodies.size(); ++b) {
    if (l.a.tail[b] != static_cast<int>(b)) continue;
    const int i = l.a.body[b];
    const double* q = l.m->body_iquat + 4 * i;
    const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    const Eigen::Matrix3d I =
        R * Eigen::Vector3d(l.m->body_inertia + 3 * i).asDiagonal() * R.transpose();
    worst = std::max(worst, rel(I, ir.bodies[b].inertia.I_C));
    worst_c = std::max(worst_c, (Eigen::Vector3d(l.m->body_ipos + 3 * i) -
                                 ir.bodies[b].inertia.p_BC).norm());
    worst_m = std::max(worst_m, std::abs(l.m->body_mass[i] - ir.bodies[b].inertia.mass));
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_EQ(worst_c, 0.0);
  EXPECT_EQ(worst_m, 0.0);
  std::printf("relative error of the compiled inertias: %.3g\n", worst);
}

TEST(MjcfBuilder, MasslessLeafIsRejectedWithItsName) {
  ModelIR ir = tree(false);
  ir.bodies[5].inertia.mass = 0.0;
  ir.bodies[5].inertia.I_C.setZero();
  try {
    build_mjcf({&ir});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("e is massless"), std::string::npos) << e.what();
  }
}

// What the simulator adds on top: joint ranges, a ground, actuators.
TEST(MjcfBuilder, OptionsAddRangesAndExtraElements) {
  ModelIR ir = tree(true);
  ir.bodies[1].limits = {-0.5, 0.75, 1.0, 10.0};
  MjcfOptions options;
  options.joint_ranges = true;
  options.timestep = 0.002;
  options.worldbody_extra = "    <geom name=\"ground\" type=\"plane\" size=\"5 5 0.1\"/>\n";
  options.model_extra = "  <actuator><motor name=\"a\" joint=\"tree/a_joint\"/></actuator>\n";
  const MjcfDocument doc = build_mjcf({&ir}, options);
  const MjModelPtr m = load_mjcf(doc.xml);
  const int j = mj_name2id(m.get(), mjOBJ_JOINT, "tree/a_joint");
  ASSERT_GE(j, 0);
  EXPECT_EQ(m->jnt_limited[j], 1);
  EXPECT_EQ(m->jnt_range[2 * j], -0.5);
  EXPECT_EQ(m->jnt_range[2 * j + 1], 0.75);
  EXPECT_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(m->ngeom, 1);
  EXPECT_EQ(m->nu, 1);
}

TEST(MjcfBuilder, SeveralAgentsGetPrefixedNames) {
  ModelIR a = tree(true), b = tree(false);
  a.name = "robot";
  b.name = "object";
  MjcfOptions options;
  options.base_poses = {Eigen::Isometry3d::Identity(), make_pose({1, 0, 0}, {0, 0, 0.3})};
  const MjcfDocument doc = build_mjcf({&a, &b}, options);
  const MjModelPtr m = load_mjcf(doc.xml);
  EXPECT_EQ(m->nv, a.nv() + b.nv());
  const auto ia = index_agent(m.get(), doc.agents[0]);
  const auto ib = index_agent(m.get(), doc.agents[1]);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, "object/e_tip"), 0);
  EXPECT_NE(ia.root_body, ib.root_body);
}

}  // namespace
