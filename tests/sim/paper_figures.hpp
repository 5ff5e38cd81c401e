#pragma once
// The paper's figures (Section IV) and the lift's purpose, asserted on a closed-loop run.
#include <gtest/gtest.h>

#include "ergolift/sim/simulation.hpp"

namespace ergolift::test {

// compression_tolerance: how far below 20 N the simulated grasps may be, for models on
// which the QP plans them at exactly the bound (the soft welds give it within their
// compliance).
// low, high: the box heights the run must reach (the paper lifts from 0.35 to 0.75 m), within
// 1 cm; a negative low skips the check (a hold).
inline void expect_paper_figures(const sim::SimReport& r, double compression_tolerance = 0.0, double low = 0.35,
                                 double high = 0.75) {
  ASSERT_FALSE(r.failed) << r.failure;
  if (low >= 0.0) {
    EXPECT_LT(r.box_height[0], low + 0.01);
    EXPECT_GT(r.box_height[1], high - 0.01);
  }
  for (int a = 0; a < 3; ++a) EXPECT_LT(r.position_error[a].max, 0.05) << "axis " << a;
  EXPECT_GE(r.compression_min, 20.0 - compression_tolerance);
  EXPECT_GE(r.planned_compression_min, 20.0 - 1e-6);
  EXPECT_FALSE(r.torque_limit_exceeded);
  EXPECT_GT(r.cop_margin_min, 0.0);  // no foot lost the ground at any tick
  // The world has no hard stops, so nothing but the controller keeps the robot's joints within
  // their position limits.
  EXPECT_LT(r.joint_limit_excess_max, 0.01)
      << r.joint_limit_excess_joint << " at t = " << r.joint_limit_excess_time << " s";
  EXPECT_EQ(r.qp_failed_ticks, 0);
  EXPECT_EQ(r.qp_relaxed_ticks, 0);
  // The references never ask a joint beyond reference_speed_fraction (0.5) of its speed limit.
  EXPECT_GT(r.reference_speed_ratio_max, 0.0);
  EXPECT_LE(r.reference_speed_ratio_max, 0.5 * (1.0 + 1e-6));
  // Following: ψ runs through every reference posture, and the robot's reference hands rise
  // with the person's, within a centimetre and a tenth of a second.
  EXPECT_GE(r.psi_min, 0.0);
  EXPECT_LT(r.psi_min, 1e-9);  // from the first posture (rounding may nudge it at the start)
  EXPECT_GT(r.psi_max, 1.0);
  EXPECT_LT(r.follow_error_max, 0.01);
  EXPECT_LT(r.follow_lag_ms, 100.0);
  // The purpose: the person's joint torques are lower than carrying the box alone.
  EXPECT_LT(r.human_torque_rms, r.human_torque_rms_alone);
}

}  // namespace ergolift::test
