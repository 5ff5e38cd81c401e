// The long run, short: twelve lifts and lowerings with the person's timing varied
// (`--motion cycles:12`, about 110 s simulated) with the robot computer in the loop. At each
// return to the bottom, against the first: psi back at the start, the box at the same
// height, the robot's feet where they were and its joints within a few hundredths of a
// radian (measured: 1.4 mm and 0.023 rad, the same after six cycles as after twelve), and
// the process's memory growing by no more than the simulator's own per-tick records; the run
// completes (no fall, no drop, no persistent QP failure) with the supervisor still
// collaborating. With the world's pyramidal friction cones the feet crept 85 mm and the
// elbows opened 0.63 rad over the same twelve cycles (firmware/rt/README.md).
#include <gtest/gtest.h>

#include <string>

#include "ergolift/gen/paper/controller.hpp"  // first: compiled once, in its library
#include "ergolift/sim/simulation.hpp"

namespace {

TEST(LongRun, TwelveVariedCyclesReturnPsiTheBoxAndTheRobotToTheStartWithoutGrowingMemory) {
  ergolift::sim::SimOptions opt;
  opt.scenario = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  opt.motion = "cycles:12:3";
  opt.drives = "memory";
  opt.references_out.clear();
  const ergolift::sim::SimReport r = ergolift::sim::run_paper_simulation(opt);
  ASSERT_FALSE(r.failed) << r.failure;
  ASSERT_TRUE(r.long_run);
  EXPECT_EQ(r.long_run_cycles, 12);
  EXPECT_EQ(r.supervisor_final_state, "collaborate");
  EXPECT_LT(r.long_run_psi_drift, 1e-3);
  EXPECT_LT(r.long_run_box_height_drift, 1e-3);  // m
  EXPECT_LT(r.long_run_foot_drift, 5e-3);        // m
  EXPECT_LT(r.long_run_posture_drift, 0.05);     // rad
  // The simulator keeps a few numbers of every tick for its report (about 24 bytes); the
  // robot computer allocates nothing after configuration (robot_computer_states_test.cpp).
  const double ticks = r.duration / 1e-3;
  EXPECT_LT((r.long_run_rss_mb[1] - r.long_run_rss_mb[0]) * 1024 * 1024 / ticks, 48.0) << "memory grew";
  EXPECT_LE(r.torque_ratio_max, 1.0 + 1e-9);
  std::printf("%s", ergolift::sim::report_summary(r).c_str());
}

}  // namespace
