// The paper scenario in closed loop (ergolift sim). The paper's figures (Section IV): per-axis
// box position error under 5 cm, grasp compression at least 20 N, no fall, while the person
// lifts the 4 kg box and moves it up and down; and the purpose: the robot follows the person
// and takes load off them. Asserted for the hold, the lift and the up-and-down motion, and
// for the hold and the lift through the robot computer's CAN stack.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "ergolift/gen/paper/controller.hpp"  // first: compiled once, in its library
#include "ergolift/scenario/scenario.hpp"
#include "ergolift/sim/human_motion.hpp"
#include "ergolift/sim/simulation.hpp"
#include "posture_checks.hpp"
#include "paper_figures.hpp"

namespace {

using ergolift::sim::SimOptions;
using ergolift::sim::SimReport;
using ergolift::test::expect_paper_figures;

SimReport run(const std::string& motion, double duration = -1.0, const std::string& drives = "none",
              const std::string& base = "truth", const std::string& box = "truth") {
  SimOptions opt;
  opt.scenario = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  opt.motion = motion;
  opt.duration = duration;
  opt.drives = drives;
  opt.base = base;
  opt.box = box;
  const SimReport r = ergolift::sim::run_paper_simulation(opt);
  std::printf("%s", ergolift::sim::report_json(r).c_str());
  return r;
}


// The measures of a run through the CAN stack against the direct connection's: the CoP
// margin within cop_tol (m), the grasp compression within compression_tol (N) and the
// person's torque RMS within rms_rel of each other.
void expect_same_measures(const SimReport& can, const SimReport& direct, double cop_tol, double rms_rel,
                          double compression_tol = 1.5) {
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(can.position_error[a].max, direct.position_error[a].max, 1e-4) << "axis " << a;
    EXPECT_NEAR(can.position_error[a].rms, direct.position_error[a].rms, 1e-4) << "axis " << a;
  }
  EXPECT_NEAR(can.orientation_error.max, direct.orientation_error.max, 1e-3);
  EXPECT_NEAR(can.cop_margin_min, direct.cop_margin_min, cop_tol);
  EXPECT_NEAR(can.compression_min, direct.compression_min, compression_tol);  // the quantised torques
  EXPECT_NEAR(can.torque_ratio_max, direct.torque_ratio_max, 0.05);
  EXPECT_NEAR(can.human_torque_rms, direct.human_torque_rms, rms_rel * direct.human_torque_rms);
}

TEST(SimAcceptance, HoldsTheBoxAtTheLowPosture) {
  const SimReport r = run("lift", 1.0);
  ASSERT_FALSE(r.failed) << r.failure;
  EXPECT_EQ(r.ticks, 1000);
  for (int a = 0; a < 3; ++a) EXPECT_LT(r.position_error[a].max, 0.005) << "axis " << a;
  EXPECT_LT(r.orientation_error.max, 0.01);
  // The QP plans at least the paper's 20 N, and the simulated robot welds give it.
  EXPECT_GE(r.planned_compression_min, 20.0 - 1e-6);
  EXPECT_GE(r.compression_min, 20.0);  // the paper's grasp compression, in simulation too
  EXPECT_FALSE(r.torque_limit_exceeded);
  EXPECT_GT(r.cop_margin_min, 0.02);
  EXPECT_EQ(r.qp_failed_ticks, 0);
  // Holding the box with the robot costs the person less than holding it alone.
  EXPECT_LT(r.human_torque_rms, r.human_torque_rms_alone);
}

// The same hold with the robot's joints through the robot computer's CAN stack (DriveMaster,
// packed CAN FD commands, simulated CiA 402 drives on the in-memory bus): one cycle of
// feedback delay and the drives' quantisation change the measures only within tolerance.
TEST(SimAcceptance, TheHoldThroughTheCanStackMatchesTheDirectConnection) {
  const SimReport direct = run("lift", 1.0, "none");
  const SimReport can = run("lift", 1.0, "memory");
  ASSERT_FALSE(direct.failed) << direct.failure;
  ASSERT_FALSE(can.failed) << can.failure;
  EXPECT_EQ(can.drives, "memory");
  expect_same_measures(can, direct, 2e-3, 0.02);
  EXPECT_EQ(can.qp_failed_ticks, 0);
}

// The report's PNG plots, drawn by gnuplot from log.csv; errors are one line and leave no plot.
TEST(SimPlots, TheHoldIsPlottedAndErrorsLeaveNoPlot) {
  namespace fs = std::filesystem;
  SimOptions opt;
  opt.scenario = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  opt.duration = 0.2;
  std::vector<ergolift::sim::SimSample> log;
  const SimReport r = ergolift::sim::run_paper_simulation(opt, &log);
  const fs::path dir = fs::temp_directory_path() / ("ergolift_plots_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);

  EXPECT_THROW(
      {
        try {
          ergolift::sim::write_plots(dir.string(), r);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("log.csv: no log to plot"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);

  std::ofstream(dir / "log.csv") << ergolift::sim::log_csv(r, log);
  const std::vector<std::string> made = ergolift::sim::write_plots(dir.string(), r);
  ASSERT_EQ(made.size(), 5u);
  for (const auto& f : made) {
    std::ifstream png(f, std::ios::binary);
    char magic[8] = {};
    png.read(magic, 8);
    EXPECT_EQ(std::string(magic, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << f;
    EXPECT_GT(fs::file_size(f), 10000u) << f;
  }
  EXPECT_TRUE(fs::exists(dir / "plots.gp"));
  EXPECT_FALSE(fs::exists(dir / ".plots.tmp"));

  // Without gnuplot on the PATH: a clear error and no plot.
  for (const auto& f : made) fs::remove(f);
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (dir / "empty").string().c_str(), 1);
  try {
    ergolift::sim::write_plots(dir.string(), r);
    ADD_FAILURE() << "expected an error without gnuplot";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot run gnuplot"), std::string::npos) << e.what();
  }
  ::setenv("PATH", path.c_str(), 1);
  for (const auto& f : made) EXPECT_FALSE(fs::exists(f)) << f;
  fs::remove_all(dir);
}

TEST(SimAcceptance, LiftMeetsThePaperFigures) { expect_paper_figures(run("lift")); }

TEST(SimAcceptance, UpAndDownMeetsThePaperFigures) { expect_paper_figures(run("updown")); }

// The robot's own base estimate (an ideal IMU and the stance foot's kinematics) in the loop
// instead of the world's base: both motions still meet the paper's figures, and the estimate
// stays within 5 mm and 1.5 cm/s of the world's (measured: 0.35 mm in both motions; 10.1 mm/s
// in the first 40 ms, while the soles' elliptic soft contacts take up the robot's first
// torques and the estimate's fixed stance sole moves, then below 3 mm/s).
TEST(SimAcceptance, BothMotionsMeetThePaperFiguresOnTheRobotsOwnBaseEstimate) {
  for (const char* motion : {"lift", "updown"}) {
    const SimReport truth = run(motion);
    const SimReport r = run(motion, -1.0, "none", "estimate");
    expect_paper_figures(r);
    EXPECT_EQ(r.base, "estimate");
    EXPECT_GT(r.base_position_error_max, 0.0) << motion;  // the estimate is the robot's own
    EXPECT_LT(r.base_position_error_max, 0.005) << motion;
    EXPECT_LT(r.base_velocity_error_max, 0.015) << motion;
    expect_same_measures(r, truth, 0.01, 0.05, 3.5);
  }
}

// And on the robot's estimates of both its base and the box (the box from the positions of
// the four hands that hold it, half the weight the robot's): both motions meet the paper's
// figures, the box's estimate within 1 cm and 0.05 rad of the world's (measured: 2.7 mm and
// 0.019 rad over the lift, the person's soft grips letting the hands' points move on the
// handles; 2.7 mm and 0.022 rad over the up-and-down motion), and the box tracking error
// stays that of the truth's within 1 cm.
TEST(SimAcceptance, BothMotionsMeetThePaperFiguresOnTheRobotsOwnBaseAndBoxEstimates) {
  for (const char* motion : {"lift", "updown"}) {
    const SimReport truth = run(motion);
    const SimReport r = run(motion, -1.0, "none", "estimate", "estimate");
    expect_paper_figures(r);
    EXPECT_EQ(r.box, "estimate");
    EXPECT_GT(r.box_estimate_position_error_max, 0.0) << motion;
    EXPECT_LT(r.box_estimate_position_error_max, 0.01) << motion;
    EXPECT_LT(r.box_estimate_orientation_error_max, 0.05) << motion;
    EXPECT_LT(r.base_position_error_max, 0.02) << motion;
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(r.position_error[a].max, truth.position_error[a].max, 0.01) << motion << " axis " << a;
    EXPECT_GE(r.compression_min, 20.0) << motion;
  }
}

// With a noisy IMU (white noise per tick: orientation 2e-4 rad, about what a fused IMU's
// orientation jitters by at 1 kHz; gyro 4e-3 rad/s, a MEMS gyro's noise density over a 1 kHz
// bandwidth) the lift on the robot's own estimates still meets the paper's figures. Measured:
// base within 4.2 mm, 9.1 mm/s and 9.1e-4 rad, CoP margin 57 mm (73 mm without the noise).
TEST(SimAcceptance, TheLiftMeetsThePaperFiguresOnANoisyImu) {
  SimOptions opt;
  opt.scenario = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  opt.motion = "lift";
  opt.base = "estimate";
  opt.box = "estimate";
  opt.imu_orientation_noise = 2e-4;
  opt.imu_gyro_noise = 4e-3;
  const SimReport r = ergolift::sim::run_paper_simulation(opt);
  std::printf("%s", ergolift::sim::report_summary(r).c_str());
  expect_paper_figures(r);
  EXPECT_GT(r.base_orientation_error_max, 1e-4);  // the noise reached the controller
  EXPECT_LT(r.base_position_error_max, 0.02);
  EXPECT_GT(r.cop_margin_min, 0.02);
}

// The whole lift through the CAN stack gives the direct connection's measures within
// tolerance (the drives quantise the torques to a thousandth of their rating).
TEST(SimAcceptance, TheLiftThroughTheCanStackMatchesTheDirectConnection) {
  const SimReport direct = run("lift", -1.0, "none");
  const SimReport can = run("lift", -1.0, "memory");
  expect_paper_figures(can);
  // Over the squat lift the feedback one cycle old and the quantised torques give CoP margins
  // 8.1 mm apart (40.3 mm through the CAN stack, 32.2 mm direct) and compressions 1.4 N apart
  // (32.1 and 33.5 N).
  expect_same_measures(can, direct, 0.01, 0.05, 3.5);
  EXPECT_NEAR(can.follow_error_max, direct.follow_error_max, 1e-3);
}

// And the up-and-down motion (which fell at 8.5 s through the CAN stack while the robot
// stood with straight legs and its arms alone followed the box).
TEST(SimAcceptance, TheUpAndDownMotionThroughTheCanStackMatchesTheDirectConnection) {
  const SimReport direct = run("updown", -1.0, "none");
  const SimReport can = run("updown", -1.0, "memory");
  expect_paper_figures(can);
  expect_same_measures(can, direct, 0.01, 0.05, 3.5);
}

// The person holds the paper box's handles squatting, balanced, the feet kept.
TEST(HumanPostures, HoldTheHandlesSquattingBalancedWithTheFeetKept) {
  using S = ergolift::gen::paper::Scenario;
  const auto scenario = ergolift::scenario::load_scenario(std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml");
  ergolift::test::expect_human_posture_at_handles<S>(scenario, ergolift::config::find_arm_joints<S, S::Robot>(ergolift::control::Agent::robot),
                                                     ergolift::config::find_arm_joints<S, S::Human>(ergolift::control::Agent::human));
}

// The robot reaches the paper box at 0.35 m with its whole body, squatting (both knees bent
// more than a radian), the soles kept and balanced, the elbows 0.6 rad off their limits.
TEST(RobotPostures, ReachTheLowBoxSquattingBalancedWithTheFeetKept) {
  using S = ergolift::gen::paper::Scenario;
  const auto scenario = ergolift::scenario::load_scenario(std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml");
  const double knees = ergolift::test::expect_robot_posture_at_handles<S>(
      scenario, ergolift::config::find_arm_joints<S, S::Robot>(ergolift::control::Agent::robot), ergolift::config::find_arm_joints<S, S::Human>(ergolift::control::Agent::human), 0.60,
      0.35, 0.6);
  EXPECT_GT(knees, 2.0);
}

// The following lag is the delay that aligns the robot's rise with the person's.
TEST(SimReport, TheFollowingLagIsTheDelayOfTheRise) {
  const double dt = 0.001;
  std::vector<double> person, robot;
  for (int k = 0; k < 6000; ++k) {
    const double t = k * dt;
    person.push_back(0.9 + 0.15 * ergolift::sim::minimum_jerk((t - 1.0) / 3.0));
    robot.push_back(0.6 + 0.15 * ergolift::sim::minimum_jerk((t - 1.12) / 3.0));
  }
  SimReport r;
  ergolift::sim::measure_following(robot, person, dt, r);
  EXPECT_NEAR(r.follow_lag_ms, 120.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 6000; ++k) worst = std::max(worst, std::abs((robot[k] - 0.6) - (person[k] - 0.9)));
  EXPECT_DOUBLE_EQ(r.follow_error_max, worst);
  // Hands that stay within a centimetre have no lag.
  std::vector<double> still(6000, 0.9);
  ergolift::sim::measure_following(still, still, dt, r);
  EXPECT_TRUE(std::isnan(r.follow_lag_ms));
}

TEST(HumanMotion, MinimumJerkIsSmoothAndMonotone) {
  using ergolift::sim::minimum_jerk;
  EXPECT_DOUBLE_EQ(minimum_jerk(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(minimum_jerk(0.5), 0.5);
  EXPECT_DOUBLE_EQ(minimum_jerk(2.0), 1.0);
  const double h = 1e-4;
  EXPECT_NEAR((minimum_jerk(h) - minimum_jerk(0.0)) / h, 0.0, 1e-6);
  for (double t = 0.0; t < 1.0; t += 0.01) EXPECT_LE(minimum_jerk(t), minimum_jerk(t + 0.01));
}

TEST(HumanMotion, RecordedFileIsInterpolatedAndCheckedByLine) {
  const auto dir = std::filesystem::temp_directory_path() / "ergolift_sim_motion_test";
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "good.csv").string(), bad = (dir / "bad.csv").string();
  std::ofstream(good) << "time,b\n0,0\n1,1\n2,1\n";
  std::ofstream(bad) << "time,b\n0,0\n1,x\n";
  ergolift::sim::HumanPose rest;
  rest.s = Eigen::VectorXd::Constant(2, 0.25);
  const ergolift::sim::RecordedMotion m(good, {"a", "b"}, rest);
  EXPECT_DOUBLE_EQ(m.duration(), 2.0);
  EXPECT_DOUBLE_EQ(m.at(0.0).s(1), 0.0);
  EXPECT_DOUBLE_EQ(m.at(1.0).s(1), 1.0);
  EXPECT_DOUBLE_EQ(m.at(5.0).s(1), 1.0);
  EXPECT_DOUBLE_EQ(m.at(0.5).s(0), 0.25);  // joints not in the file keep the rest value
  EXPECT_GT(m.at(0.5).s(1), 0.0);
  EXPECT_LT(m.at(0.5).s(1), 1.0);
  try {
    ergolift::sim::RecordedMotion(bad, {"a", "b"}, rest);
    FAIL() << "no error for a bad number";
  } catch (const ergolift::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
