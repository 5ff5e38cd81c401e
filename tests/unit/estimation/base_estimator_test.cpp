// BaseEstimator against synthetic truth: a robot whose joints and base orientation move
// while its left foot stays put, then, once the right foot carries the load, while the right
// foot stays put. Fed the IMU's orientation and angular velocity and the joints, the
// estimate is the truth (position to 1e-12 m, velocity to the finite differences'
// accuracy), does not jump at the stance switch, ignores a load shift inside the hysteresis,
// and allocates nothing.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <Eigen/Geometry>

#include "ergolift/estimation/base_estimator.hpp"
#include "ergolift/gen/control_reference/scenario.hpp"
#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift;

template <class S>
class BaseEstimatorTest : public ::testing::Test {
 protected:
  using Robot = typename S::Robot;
  using Joints = Eigen::Matrix<double, Robot::n_joints, 1>;

  static Eigen::Matrix3d R_at(double t) {
    return (Eigen::AngleAxisd(0.2 * std::sin(t), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(0.1 * std::sin(2 * t), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(0.05 * std::cos(3 * t), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }
  static Joints s_at(double t) {
    Joints s;
    for (int j = 0; j < Robot::n_joints; ++j) s(j) = 0.1 * std::sin(1.3 * t + 0.7 * j);
    return s;
  }
  static Joints s_dot_at(double t) {
    Joints s;
    for (int j = 0; j < Robot::n_joints; ++j) s(j) = 0.13 * std::cos(1.3 * t + 0.7 * j);
    return s;
  }
  // Where foot k is relative to the base origin (inertial axes) at time t.
  static Eigen::Vector3d r_BF(int k, double t) {
    rbd::Configuration<Robot> q;
    q.R_IB = R_at(t);
    q.s = s_at(t);
    rbd::Workspace<Robot> ws;
    rbd::forward_kinematics<Robot>(q, ws);
    int n = 0;
    for (const auto& c : S::contacts)
      if (c.agent == control::Agent::robot && c.kind == control::ContactKind::foot && n++ == k)
        return rbd::frame_position<Robot>(ws, c.frame);
    return Eigen::Vector3d::Zero();
  }
};

using Scenarios = ::testing::Types<gen::paper::Scenario, gen::control_reference::Scenario>;
TYPED_TEST_SUITE(BaseEstimatorTest, Scenarios);

TYPED_TEST(BaseEstimatorTest, FollowsTheTruthThroughAStanceSwitch) {
  using T = BaseEstimatorTest<TypeParam>;
  estimation::BaseEstimator<TypeParam> estimator;
  ASSERT_EQ(estimator.feet(), 2);
  constexpr double kDt = 1e-3, kSwitch = 1.0;
  // Truth: the left foot at p_L until kSwitch, then the right foot where it was then.
  const Eigen::Vector3d p_L(0.1, 0.2, 0.0);
  auto p_IB_left = [&](double t) { return Eigen::Vector3d(p_L - T::r_BF(0, t)); };
  const Eigen::Vector3d p_R = p_IB_left(kSwitch) + T::r_BF(1, kSwitch);
  auto p_IB = [&](double t) { return t <= kSwitch ? p_IB_left(t) : Eigen::Vector3d(p_R - T::r_BF(1, t)); };
  rbd::Configuration<typename TypeParam::Robot> q0;
  q0.p_IB = p_IB(0.0);
  q0.R_IB = T::R_at(0.0);
  q0.s = T::s_at(0.0);
  estimator.reset(q0);

  double position_error = 0.0, velocity_error = 0.0, jump = 0.0;
  Eigen::Vector3d previous = q0.p_IB;
  constexpr double h = 1e-6;
  for (int k = 1; k <= 2000; ++k) {
    const double t = k * kDt;
    // The IMU's angular velocity in the base frame, from the orientation's derivative.
    const Eigen::AngleAxisd dR(T::R_at(t + h) * T::R_at(t - h).transpose());
    const Eigen::Vector3d omega_B = T::R_at(t).transpose() * (dR.angle() / (2 * h) * dR.axis());
    // The load moves to the right foot just before the switch instant, past the hysteresis.
    const std::array<double, 2> fz = t < kSwitch - 0.5 * kDt ? std::array<double, 2>{500, 100}
                                                             : std::array<double, 2>{100, 500};
    estimator.update(T::R_at(t), omega_B, T::s_at(t), T::s_dot_at(t), fz);
    const auto& q = estimator.configuration();
    if (std::abs(t - kSwitch) > 1.5 * kDt) {  // the switch tick's own foot is the new one
      position_error = std::max(position_error, (q.p_IB - p_IB(t)).norm());
      const Eigen::Vector3d v_true = (p_IB(t + h) - p_IB(t - h)) / (2 * h);
      velocity_error = std::max(velocity_error, (estimator.velocity().template head<3>() - v_true).norm());
    }
    jump = std::max(jump, (q.p_IB - previous).norm());
    previous = q.p_IB;
  }
  EXPECT_EQ(estimator.switches(), 1);
  EXPECT_EQ(estimator.stance(), 1);
  EXPECT_LT(position_error, 1e-12);
  EXPECT_LT(velocity_error, 1e-6);
  EXPECT_LT(jump, 2e-3);  // the base moves at most ~1 mm per tick here: no jump at the switch
  EXPECT_LT((estimator.anchor(1) - p_R).norm(), 1e-9);
}

TYPED_TEST(BaseEstimatorTest, ALoadShiftInsideTheHysteresisKeepsTheStanceFootAndAllocatesNothing) {
  using T = BaseEstimatorTest<TypeParam>;
  estimation::BaseEstimator<TypeParam> estimator;
  rbd::Configuration<typename TypeParam::Robot> q0;
  q0.R_IB = T::R_at(0.0);
  q0.s = T::s_at(0.0);
  estimator.reset(q0);
  test::HeapCounter counter;
  for (int k = 1; k <= 1000; ++k) {
    const std::array<double, 2> fz{300.0, k % 2 ? 440.0 : 300.0};  // at most 1.47 times
    estimator.update(T::R_at(0.0), Eigen::Vector3d::Zero(), T::s_at(0.0), T::s_dot_at(0.0) * 0.0, fz);
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_EQ(estimator.switches(), 0);
  EXPECT_EQ(estimator.stance(), 0);
  EXPECT_LT((estimator.configuration().p_IB - q0.p_IB).norm(), 1e-12);
}

}  // namespace
