// TorqueClamp: torques within the drives' effort limits pass unchanged; beyond them each
// joint is clamped to its limit with its sign and counted; a torque that is not a number
// becomes zero and is counted; the ticks with a clamp are counted; nothing is allocated.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/safety/torque_clamp.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift;
using Robot = gen::paper::Scenario::Robot;
using Clamp = safety::TorqueClamp<Robot>;

TEST(TorqueClamp, PassesTorquesWithinTheLimitsAndClampsTheOthersToTheirLimit) {
  Clamp clamp;
  for (int j = 0; j < Robot::n_joints; ++j) ASSERT_GT(clamp.limit(j), 0.0) << Robot::joint_names[j];
  Clamp::Torques tau;
  for (int j = 0; j < Robot::n_joints; ++j) tau(j) = 0.9 * clamp.limit(j) * (j % 2 ? -1.0 : 1.0);
  const Clamp::Torques within = tau;
  EXPECT_EQ(clamp.apply(tau), 0);
  EXPECT_EQ(tau, within);
  tau(0) = 3.0 * clamp.limit(0);
  tau(1) = -49670.0 * clamp.limit(1);
  tau(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(clamp.apply(tau), 3);
  EXPECT_DOUBLE_EQ(tau(0), clamp.limit(0));
  EXPECT_DOUBLE_EQ(tau(1), -clamp.limit(1));
  EXPECT_EQ(tau(2), 0.0);
  for (int j = 3; j < Robot::n_joints; ++j) EXPECT_EQ(tau(j), within(j));
  EXPECT_EQ(clamp.clamped_joints(), 3u);
  EXPECT_EQ(clamp.clamped_ticks(), 1u);
}

TEST(TorqueClamp, CountsTheTicksWithAClampAndAllocatesNothing) {
  Clamp clamp;
  Clamp::Torques tau = Clamp::Torques::Zero();
  test::HeapCounter counter;
  for (int k = 0; k < 1000; ++k) {
    tau(5) = (k % 4 == 0 ? 2.0 : 0.5) * clamp.limit(5);
    clamp.apply(tau);
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_EQ(clamp.clamped_ticks(), 250u);
  EXPECT_EQ(clamp.clamped_joints(), 250u);
}

TEST(TorqueClamp, LimitsEachJointsChangeToItsRateAfterTheFirstCommand) {
  // 100 effort limits per second at 1 kHz: a tenth of the limit per command.
  Clamp clamp(100.0, 0.001);
  Clamp::Torques tau = Clamp::Torques::Zero();
  tau(3) = 0.8 * clamp.limit(3);  // the first command: the drives' gravity torques at once
  EXPECT_EQ(clamp.apply(tau), 0);
  EXPECT_DOUBLE_EQ(tau(3), 0.8 * clamp.limit(3));
  tau(3) = -0.8 * clamp.limit(3);  // a step of 1.6 limits: ramps by 0.1 per command
  Clamp::Torques ramp = tau;
  EXPECT_EQ(clamp.apply(ramp), 1);
  EXPECT_NEAR(ramp(3), 0.7 * clamp.limit(3), 1e-12);
  EXPECT_NEAR(clamp.largest_step(), 1.6, 1e-12);
  int commands = 1;
  while (ramp(3) > tau(3)) {
    ramp = tau;
    clamp.apply(ramp);
    ASSERT_LT(++commands, 100);
  }
  EXPECT_EQ(commands, 16);  // 1.6 limits at 0.1 per command
  EXPECT_EQ(clamp.rate_limited_ticks(), 15u);
  EXPECT_EQ(clamp.clamped_ticks(), 0u);
  // Within the rate: unchanged.
  Clamp::Torques small = tau;
  small(3) += 0.05 * clamp.limit(3);
  const Clamp::Torques asked = small;
  EXPECT_EQ(clamp.apply(small), 0);
  EXPECT_EQ(small, asked);
  // After reset() the next command starts afresh.
  clamp.reset();
  Clamp::Torques again = Clamp::Torques::Zero();
  EXPECT_EQ(clamp.apply(again), 0);
  EXPECT_EQ(again, Clamp::Torques::Zero());
}

TEST(TorqueClamp, TheRateLimitNeverTakesATorqueBeyondItsEffortLimit) {
  Clamp clamp(1000.0, 0.001);
  Clamp::Torques tau = Clamp::Torques::Constant(0.0);
  clamp.apply(tau);
  for (int k = 0; k < 50; ++k) {
    tau = Clamp::Torques::Constant(k % 2 ? 5e4 : -5e4);
    EXPECT_GT(clamp.apply(tau), 0);
    for (int j = 0; j < Robot::n_joints; ++j) ASSERT_LE(std::abs(tau(j)), clamp.limit(j) * (1 + 1e-12)) << j;
  }
}

}  // namespace
