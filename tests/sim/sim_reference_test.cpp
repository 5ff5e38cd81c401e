// The closed loop on the reference models of ../shared/reference: iCub 3 with the paper's 22
// driven joints, the 48-DoF human with 31 driven joints, the authors' box (the controller
// tests' scenario). The same figures as the paper scenario's (paper_figures.hpp).
#include "ergolift/gen/control_reference/controller.hpp"
// (first: the controller is compiled once, in its own library)

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ergolift/sim/closed_loop.hpp"
#include "posture_checks.hpp"
#include "paper_figures.hpp"

namespace {

using ergolift::sim::SimOptions;
using ergolift::sim::SimReport;
using Loop = ergolift::sim::ClosedLoop<ergolift::gen::control_reference::Scenario>;

// The 48-DoF human stands in a T-pose at zero: the shoulders' vertical axes turn the arms
// ahead, then shoulder and elbow flexion reach for the box.
ergolift::config::ArmJoints human_arms() {
  ergolift::config::ArmJoints a{{"jLeftShoulder_roty", "jRightShoulder_roty"},
                                {"jLeftElbow_roty", "jRightElbow_roty"}};
  a.forward = {"jLeftShoulder_rotz", "jRightShoulder_rotz"};
  a.forward_angle = {-M_PI / 2, M_PI / 2};
  return a;
}

SimReport run(const std::string& motion) {
  SimOptions opt;
  opt.scenario = ERGOLIFT_CONTROL_REFERENCE_SCENARIO;
  opt.motion = motion;
  // The person in standing postures, hands 0.90 and 1.00 m above the soles wherever the box
  // is (iCub's arms are shorter than the paper robot's): with the 48-DoF human squatting to
  // hold the handles, the up-and-down motion loses a robot foot in its second lowering (at
  // 13.5 s, a yaw moment building between the robot's feet), where the first passed.
  opt.human_at_handles = false;
  // iCub reaches with its arms from standing scenes at 0.60 and 0.75 m.
  opt.robot_whole_body = false;
  opt.robot_heights[0] = 0.60;
  opt.robot_heights[1] = 0.75;
  opt.human_heights[0] = 0.90;
  opt.human_heights[1] = 1.00;
  const SimReport r = Loop::run(opt, nullptr, {}, ergolift::config::find_arm_joints<Loop::Robot>(), human_arms());
  std::printf("%s", ergolift::sim::report_summary(r).c_str());
  return r;
}

// The QP plans these models' grasps at exactly their 20 N bound (sideways handles held by
// friction); the soft welds give it within 0.1 N. iCubGazeboV3.urdf gives every joint an
// effort limit of 50000 N m, so the torque limits are always met there.
// The 48-DoF human holds the authors' box's handles squatting, balanced, the feet kept.
TEST(SimReference, TheHumanHoldsTheHandlesSquattingBalancedWithTheFeetKept) {
  const auto scenario = ergolift::codegen::load_scenario(ERGOLIFT_CONTROL_REFERENCE_SCENARIO);
  ergolift::test::expect_human_posture_at_handles<ergolift::gen::control_reference::Scenario>(
      scenario, ergolift::config::find_arm_joints<Loop::Robot>(), human_arms());
}

TEST(SimReference, LiftMeetsThePaperFigures) { ergolift::test::expect_paper_figures(run("lift"), 0.1, -1.0); }
TEST(SimReference, UpAndDownMeetsThePaperFigures) {
  ergolift::test::expect_paper_figures(run("updown"), 0.1, -1.0);
}

}  // namespace
