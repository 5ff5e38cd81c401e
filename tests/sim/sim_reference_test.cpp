// The closed loop on the reference models of ../shared/reference: iCub 3 with the paper's 22
// driven joints, the 48-DoF human with 31 driven joints, the authors' box (the controller
// tests' scenario). The paper scenario's figures (paper_figures.hpp), as far as they hold.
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

SimReport report(const SimOptions& opt) {
  const SimReport r = Loop::run(opt, nullptr, {}, ergolift::config::find_arm_joints<ergolift::gen::control_reference::Scenario, Loop::Robot>(ergolift::control::Agent::robot), human_arms());
  std::printf("%s", ergolift::sim::report_summary(r).c_str());
  return r;
}

// iCub reaching with its arms alone, standing, from scenes at 0.60 and 0.75 m; the person
// in standing postures, hands 0.90 and 1.00 m above the soles wherever the box is, the
// welds keeping the offset (with the 48-DoF human squatting to hold the handles, the
// up-and-down motion lost a robot foot in its second lowering).
SimReport run_standing(const std::string& motion) {
  SimOptions opt;
  opt.scenario = ERGOLIFT_CONTROL_REFERENCE_SCENARIO;
  opt.motion = motion;
  opt.robot_whole_body = false;
  opt.robot_heights[0] = 0.60;
  opt.robot_heights[1] = 0.75;
  opt.human_at_handles = false;
  opt.human_heights[0] = 0.90;
  opt.human_heights[1] = 1.00;
  return report(opt);
}

// The QP plans these models' grasps at exactly their bound (sideways handles held by
// friction), which the scenario sets at 22 N, so that the soft welds' compliance (up to
// 1.3 N in the squat up-and-down motion) leaves the 20 N the paper asks. iCubGazeboV3.urdf gives every joint an effort limit
// of 50000 N m, so the torque limits are always met there.
// The 48-DoF human holds the authors' box's handles squatting, balanced, the feet kept.
TEST(SimReference, TheHumanHoldsTheHandlesSquattingBalancedWithTheFeetKept) {
  const auto scenario = ergolift::scenario::load_scenario(ERGOLIFT_CONTROL_REFERENCE_SCENARIO);
  ergolift::test::expect_human_posture_at_handles<ergolift::gen::control_reference::Scenario>(
      scenario, ergolift::config::find_arm_joints<ergolift::gen::control_reference::Scenario, Loop::Robot>(ergolift::control::Agent::robot), human_arms());
}

// iCub reaches the authors' box at 0.35 m with its whole body, knees bent, soles kept, balanced.
TEST(SimReference, TheRobotReachesTheLowBoxWithItsKneesBent) {
  const auto scenario = ergolift::scenario::load_scenario(ERGOLIFT_CONTROL_REFERENCE_SCENARIO);
  const double knees = ergolift::test::expect_robot_posture_at_handles<ergolift::gen::control_reference::Scenario>(
      scenario, ergolift::config::find_arm_joints<ergolift::gen::control_reference::Scenario, Loop::Robot>(ergolift::control::Agent::robot), human_arms(), 0.55, 0.35, 0.6);
  EXPECT_GT(knees, 1.0);
  std::printf("knees bent %.2f rad in all\n", knees);
}

TEST(SimReference, StandingLiftMeetsThePaperFigures) {
  ergolift::test::expect_paper_figures(run_standing("lift"), 0.0, -1.0);
}
TEST(SimReference, StandingUpAndDownMeetsThePaperFigures) {
  ergolift::test::expect_paper_figures(run_standing("updown"), 0.0, -1.0);
}

// The paper's 0.35 -> 0.75 m lift and its up-and-down motion, iCub squatting with its whole
// body from a standing scene at 0.55 m, the 48-DoF human squatting to hold the handles, their
// welds twice as stiff as the default (time constant 5 ms: with 10 ms a vibration between the
// robot's feet grew from 2.0 s and tipped it at 2.8 s). Both complete with every measure
// (host/sim/loop/README.md); without the posture in the robot's angular momentum reference
// (robot_posture_momentum_gain 0) the up-and-down motion fell in its first lowering.
SimOptions squat(const std::string& motion) {
  SimOptions opt;
  opt.scenario = ERGOLIFT_CONTROL_REFERENCE_SCENARIO;
  opt.motion = motion;
  opt.robot_stand_height = 0.55;
  opt.human_weld_timeconst = 0.005;
  opt.reference_postures = 5;
  return opt;
}
TEST(SimReference, SquatLiftMeetsThePaperFigures) {
  const SimReport r = report(squat("lift"));
  ergolift::test::expect_paper_figures(r);
  EXPECT_GT(r.cop_margin_min, 0.02);
}
TEST(SimReference, SquatUpAndDownMeetsThePaperFigures) {
  ergolift::test::expect_paper_figures(report(squat("updown")));
}

}  // namespace
