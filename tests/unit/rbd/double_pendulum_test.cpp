// Fixed-base double pendulum: the algorithms against the textbook closed forms.
#include <cmath>

#include <gtest/gtest.h>

#include "ergolift/rbd/algorithms.hpp"
#include "test_models.hpp"

namespace rbd = ergolift::rbd;
using P = rbd::test_models::DoublePendulum;

namespace {

constexpr double g0 = 9.81;

struct PendulumCase {
  double q1, q2, qd1, qd2;
};

class DoublePendulumTest : public ::testing::TestWithParam<PendulumCase> {};

}  // namespace

TEST_P(DoublePendulumTest, ClosedFormDynamics) {
  const PendulumCase c = GetParam();
  rbd::Configuration<P> q;
  q.s << c.q1, c.q2;
  rbd::Velocity<P> nu;
  nu << c.qd1, c.qd2;
  rbd::Workspace<P> ws;
  rbd::forward_kinematics(q, ws);

  // Rotation about +y takes (0, 0, -l) to (-l sin q, 0, -l cos q).
  const double I1 = P::Iy1, I2 = P::Iy2, m1 = P::m1, m2 = P::m2, l1 = P::l1, lc1 = P::lc1, lc2 = P::lc2;
  const double c2 = std::cos(c.q2), s2 = std::sin(c.q2);
  Eigen::Matrix2d M_ref;
  M_ref(0, 0) = I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2);
  M_ref(0, 1) = M_ref(1, 0) = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
  M_ref(1, 1) = I2 + m2 * lc2 * lc2;
  const double k = m2 * l1 * lc2 * s2;
  Eigen::Vector2d g_ref(g0 * (m1 * lc1 * std::sin(c.q1) + m2 * (l1 * std::sin(c.q1) + lc2 * std::sin(c.q1 + c.q2))),
                        g0 * m2 * lc2 * std::sin(c.q1 + c.q2));
  Eigen::Vector2d h_ref = g_ref + Eigen::Vector2d(-k * (2.0 * c.qd1 * c.qd2 + c.qd2 * c.qd2), k * c.qd1 * c.qd1);

  rbd::MassMatrix<P> M;
  rbd::Velocity<P> h, g;
  rbd::mass_matrix(ws, M);
  rbd::bias_forces(ws, nu, h);
  rbd::gravity_torques(ws, g);
  EXPECT_LT((M - M_ref).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((h - h_ref).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((g - g_ref).cwiseAbs().maxCoeff(), 1e-13);

  // Elbow and tip frames.
  const Eigen::Vector3d elbow(-l1 * std::sin(c.q1), 0.0, -l1 * std::cos(c.q1));
  const Eigen::Vector3d tip = elbow + Eigen::Vector3d(-0.9 * std::sin(c.q1 + c.q2), 0.0, -0.9 * std::cos(c.q1 + c.q2));
  EXPECT_LT((rbd::frame_pose(ws, 0).translation() - elbow).norm(), 1e-15);
  EXPECT_LT((rbd::frame_pose(ws, 1).translation() - tip).norm(), 1e-15);
  rbd::FrameJacobian<P> J;
  rbd::frame_jacobian(ws, 1, J);
  // d tip / d q1 = (-(tip_z), 0, tip_x) rotated: x = -l1 s1 - l2 s12, z = -l1 c1 - l2 c12.
  Eigen::Matrix<double, 6, 2> J_ref = Eigen::Matrix<double, 6, 2>::Zero();
  J_ref(0, 0) = tip.z();
  J_ref(2, 0) = -tip.x();
  J_ref(0, 1) = tip.z() - elbow.z();
  J_ref(2, 1) = -(tip.x() - elbow.x());
  J_ref(4, 0) = J_ref(4, 1) = 1.0;
  EXPECT_LT((J - J_ref).cwiseAbs().maxCoeff(), 1e-15);

  // Centre of mass and centroidal momentum in the plane.
  const Eigen::Vector3d c1(-lc1 * std::sin(c.q1), 0.0, -lc1 * std::cos(c.q1));
  const Eigen::Vector3d cc2 = elbow + Eigen::Vector3d(-lc2 * std::sin(c.q1 + c.q2), 0.0, -lc2 * std::cos(c.q1 + c.q2));
  EXPECT_LT((rbd::center_of_mass(ws) - (m1 * c1 + m2 * cc2) / (m1 + m2)).norm(), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(States, DoublePendulumTest,
                         ::testing::Values(PendulumCase{0.0, 0.0, 0.0, 0.0}, PendulumCase{0.3, -0.8, 1.2, -0.5},
                                           PendulumCase{-2.1, 1.7, -0.4, 2.3}, PendulumCase{3.0, 3.1, 5.0, 4.0}));

TEST(DoublePendulum, RotatedFixedBaseTurnsGravity) {
  // Hanging the pendulum from a base turned by pi about x flips it upright: g(q) changes sign.
  rbd::Configuration<P> q, q_flipped;
  q.s << 0.4, -0.3;
  q_flipped = q;
  q_flipped.R_IB << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  q_flipped.p_IB << 0.5, 0.2, 1.0;
  rbd::Workspace<P> ws, ws_flipped;
  rbd::forward_kinematics(q, ws);
  rbd::forward_kinematics(q_flipped, ws_flipped);
  rbd::Velocity<P> g, g_flipped;
  rbd::gravity_torques(ws, g);
  rbd::gravity_torques(ws_flipped, g_flipped);
  // The joint axis flips too (y -> -y), so the torques about the joint axes keep their sign
  // relation: rotation by pi about x maps gravity (0,0,-g) to (0,0,+g) in the pendulum plane.
  EXPECT_LT((g + g_flipped).cwiseAbs().maxCoeff(), 1e-12);
}
