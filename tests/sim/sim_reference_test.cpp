// The closed loop on the reference models of ../shared/reference: iCub 3 with the paper's 22
// driven joints, the 48-DoF human with 31 driven joints, the authors' box (the controller
// tests' scenario). The same figures as the paper scenario's (sim_acceptance_test.cpp).
#include "ergolift/gen/control_reference/controller.hpp"
// (first: the controller is compiled once, in its own library)

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ergolift/sim/closed_loop.hpp"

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

SimReport run(const std::string& motion, double duration = -1.0) {
  SimOptions opt;
  opt.scenario = ERGOLIFT_CONTROL_REFERENCE_SCENARIO;
  opt.motion = motion;
  opt.duration = duration;
  // iCub's arms are shorter than the paper robot's: the person raises their hands 0.1 m.
  opt.human_heights[0] = 0.90;
  opt.human_heights[1] = 1.00;
  const SimReport r = Loop::run(opt, nullptr, {}, ergolift::config::find_arm_joints<Loop::Robot>(), human_arms());
  std::printf("%s", ergolift::sim::report_summary(r).c_str());
  return r;
}

void expect_paper_figures(const SimReport& r) {
  ASSERT_FALSE(r.failed) << r.failure;
  for (int a = 0; a < 3; ++a) EXPECT_LT(r.position_error[a].max, 0.05) << "axis " << a;
  // The QP plans the grasps at exactly their 20 N bound on these models; the soft welds give
  // it within their compliance.
  EXPECT_GE(r.planned_compression_min, 20.0 - 1e-6);
  EXPECT_GE(r.compression_min, 20.0 - 0.1);
  EXPECT_FALSE(r.torque_limit_exceeded);  // iCubGazeboV3.urdf says 50000 N m: always met
  EXPECT_GT(r.cop_margin_min, 0.0);
  EXPECT_EQ(r.qp_failed_ticks, 0);
  EXPECT_GT(r.psi_max, 1.0);
  EXPECT_LT(r.follow_error_max, 0.01);
  EXPECT_LT(r.human_torque_rms, r.human_torque_rms_alone);
}

TEST(SimReference, LiftMeetsThePaperFigures) { expect_paper_figures(run("lift")); }
TEST(SimReference, UpAndDownMeetsThePaperFigures) { expect_paper_figures(run("updown")); }

}  // namespace
