// The fault suite: each fault of `ergolift sim --inject` in the lift (at 2.5 s, rising) and
// in the up-and-down motion (at 6.5 s, lowering), with the robot computer in the loop
// (--drives memory). For every fault that the ladder survives today: the robot stays up
// (the run completes: no fall, the box not dropped, the QP never failing persistently, the
// CoP inside the feet), no commanded torque beyond the effort limits, the supervisor's
// reaction engaged within its stated ticks of the fault, and the run ending in the expected
// state. Both hands letting go is asserted in the lift only: detected by the box's tilt, the
// box swings from the robot's point holds, which hold its pivot; lowering, the pivot is
// 0.15 m below where it was held 1.8 s after the release (the box dropped). An arm's bus off is not asserted (its drives hold their joints,
// which the controller does not plan for). firmware/rt/README.md has both.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ergolift/gen/paper/controller.hpp"  // first: compiled once, in its library
#include "ergolift/safety/supervisor.hpp"
#include "ergolift/sim/fault_injection.hpp"
#include "ergolift/sim/simulation.hpp"

namespace {

using ergolift::sim::SimOptions;
using ergolift::sim::SimReport;

struct Case {
  const char* fault;       // FAULT (the time is the motion's)
  // The state the supervisor must enter; "" for none (no safe_hold, hold_alone or fault after
  // the fault); "any" where the fault's effect is random (frames lost at random) or depends on
  // the QP's data (an iteration cap that a QP solved without a change passes).
  const char* reaction;
  int max_ticks;           // within this many ticks of the fault
  const char* final_state;
};

// The stated ticks (safety::SupervisorParameters' defaults, 1 ms ticks), with the cycles
// the fault takes to reach the robot computer: the feedback timeout (3) and the master's
// heartbeat timeout (150 ms) are the drives' own.
const ergolift::safety::SupervisorParameters kTicks{};
const std::vector<Case> kCases = {
    {"let_go:one", "", 0, "collaborate"},  // the other hand carries the person's share
    // Within the person's age limit (50 ms): no reaction to the stop itself; lowering, the
    // first sample after it is 50 ms of motion away and the QP fails for a few ticks, which
    // engages safe hold on the failures.
    {"person_stop:0.05", "any", 0, "collaborate"},
    {"person_stop:1", "safe_hold", kTicks.person_stale_ticks + 50 + 2, "collaborate"},
    {"person_nan:0.01", "safe_hold", kTicks.person_invalid_ticks + 1, "collaborate"},
    {"can_loss:0.01", "any", 0, "collaborate"},
    {"can_burst:20:left_leg", "safe_hold", kTicks.feedback_lost_ticks + 3 + 1, "collaborate"},
    // A drive lost: fault, then the controlled lowering after fault_lower_ticks.
    {"heartbeat_lost:l_elbow", "fault", 150 + 50 + 2, "controlled_lower"},
    {"emcy:torso_yaw", "fault", 2, "controlled_lower"},
    {"qp_infeasible:10", "any", 0, "collaborate"},
    {"encoder_spike:l_knee", "", 0, "collaborate"},  // replaced by the prediction, counted
    {"overrun:5", "", 0, "collaborate"},             // one late cycle: below overrun_ticks
    {"heavy_box:8", "", 0, "collaborate"},
    // The person's data 0.2 m off the box the robot holds: for good, the robot stays in safe
    // hold (it cannot tell which is right) and lowers the box after safe_hold_ticks; for
    // 0.1 s, it recovers and collaborates again.
    {"ref_jump:0.2", "safe_hold", kTicks.references_ticks + 1, "controlled_lower"},
    {"ref_jump:0.2:0.1", "safe_hold", kTicks.references_ticks + 1, "collaborate"},
};

SimReport run(const std::string& motion, const std::string& inject) {
  SimOptions opt;
  opt.scenario = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  opt.motion = motion;
  opt.drives = "memory";
  opt.inject = inject;
  opt.references_out.clear();
  return ergolift::sim::run_paper_simulation(opt);
}

void check(const std::string& motion, double at) {
  for (const Case& c : kCases) {
    const std::string fault = c.fault;
    const double t_fault = fault.rfind("heavy_box", 0) == 0 ? 0.0 : at;
    const std::string inject = fault + "@" + std::to_string(t_fault);
    SCOPED_TRACE(motion + " " + inject);
    const SimReport r = run(motion, inject);
    EXPECT_FALSE(r.failed) << r.failure;
    EXPECT_GT(r.cop_margin_min, -1e-4) << "the robot's CoP left its feet";
    EXPECT_LE(r.torque_ratio_max, 1.0 + 1e-9);
    // Held or lowered: never more than 0.2 m below the lift's lowest height (0.35 m).
    EXPECT_GE(r.box_height[0], 0.35 - 0.2);
    EXPECT_EQ(r.supervisor_final_state, c.final_state);
    const auto is_reaction = [&](const ergolift::sim::SupervisorEvent& e) {
      return e.time >= t_fault - 1e-9 && (e.to == "safe_hold" || e.to == "hold_alone" || e.to == "fault");
    };
    const ergolift::sim::SupervisorEvent* reaction = nullptr;
    for (const auto& e : r.supervisor_events)
      if (is_reaction(e) && reaction == nullptr) reaction = &e;
    if (std::string(c.reaction).empty()) {
      for (const auto& e : r.supervisor_events)
        EXPECT_FALSE(is_reaction(e)) << "unexpected " << e.from << " -> " << e.to << " at " << e.time << " s (" << e.cause << ")";
    } else if (std::string(c.reaction) != "any") {
      ASSERT_NE(reaction, nullptr) << "no reaction";
      EXPECT_EQ(reaction->to, c.reaction) << reaction->cause;
      EXPECT_LE((reaction->time - t_fault) / 1e-3, c.max_ticks + 1e-6) << reaction->cause;
    }
    if (fault.rfind("encoder_spike", 0) == 0) {
      EXPECT_GE(r.encoder_readings_replaced, 1u);
    }
    if (fault.rfind("can_", 0) == 0) {
      EXPECT_GT(r.can_frames_lost, 0u);
    }
  }
}

TEST(FaultSuite, EveryFaultInTheLiftLeavesTheRobotUpTheBoxHeldAndTorquesWithinLimits) { check("lift", 2.5); }

TEST(FaultSuite, EveryFaultWhileLoweringInTheUpAndDownMotionLeavesTheRobotUp) { check("updown", 6.5); }

TEST(FaultSuite, TheSpecificationIsCheckedBeforeAnythingRuns) {
  for (const char* bad : {"let_go:one", "let_go:three@1", "person_stop@1", "person_stop:x@1", "warp:1@2",
                          "can_loss:2@1", "person_nan:0.1@-1", "overrun:5:6@1", "peer_garbage:0@1", "ref_jump:x@1",
                          "ref_jump:0.2:0@1"})
    EXPECT_THROW(ergolift::sim::parse_faults(bad), ergolift::InputError) << bad;
  const auto f = ergolift::sim::parse_faults("can_burst:20:left_leg@2.5,encoder_spike:l_knee:0.2@3");
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].target, "left_leg");
  EXPECT_DOUBLE_EQ(f[0].value, 20.0);
  EXPECT_DOUBLE_EQ(f[1].value, 0.2);
  EXPECT_DOUBLE_EQ(f[1].time, 3.0);
  SimOptions opt;
  opt.scenario = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  opt.drives = "memory";
  opt.references_out.clear();
  opt.inject = "bus_off:no_such_bus@1";
  EXPECT_THROW(ergolift::sim::run_paper_simulation(opt), ergolift::InputError);
  opt.inject = "emcy:no_such_joint@1";
  EXPECT_THROW(ergolift::sim::run_paper_simulation(opt), ergolift::InputError);
  opt.inject = "peer_garbage:2@1";  // over udp only
  EXPECT_THROW(ergolift::sim::run_paper_simulation(opt), ergolift::InputError);
  opt.drives = "none";
  opt.inject = "emcy:torso_yaw@1";
  EXPECT_THROW(ergolift::sim::run_paper_simulation(opt), ergolift::InputError);
}

// Both hands let go as the box rises: the box's tilt engages hold_alone (the box needs
// about 0.1 s to tilt the watch's 0.25 rad, then box_tilt_ticks), the box swings from the
// robot's hands about the line between them, the robot holds that pivot and stays up, the
// box never below its start and the torques within their limits.
TEST(FaultSuite, BothHandsLettingGoInTheLiftLeaveTheBoxHangingFromTheRobotsHands) {
  const double at = 2.5;
  const SimReport r = run("lift", "let_go:both@" + std::to_string(at));
  EXPECT_FALSE(r.failed) << r.failure;
  EXPECT_GT(r.cop_margin_min, 0.01) << "the robot's CoP came near its feet's edges";
  EXPECT_LE(r.torque_ratio_max, 1.0 + 1e-9);
  EXPECT_GE(r.box_height[0], 0.35 - 0.2);
  EXPECT_EQ(r.supervisor_final_state, "hold_alone");
  bool engaged = false;
  for (const auto& e : r.supervisor_events)
    if (e.to == "hold_alone") {
      engaged = true;
      EXPECT_LE((e.time - at) / 1e-3, 100 + kTicks.box_tilt_ticks + 10) << e.cause;
    }
  EXPECT_TRUE(engaged);
}

}  // namespace
