// What a lift through the planner's postures reads of a references file (planned_postures.hpp), and a hold at
// the planner's first posture in closed loop: the planned posture is what the paper plans
// for, a lower joint-torque load on the person than the built-in squat.
#include "ergolift/gen/paper/controller.hpp"  // first: compiled once, in its library

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "ergolift/scenario/scenario.hpp"
#include "ergolift/planner/run_plan.hpp"
#include "ergolift/sim/planned_postures.hpp"
#include "ergolift/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using ergolift::sim::read_planned_postures;

const std::vector<std::string_view> kRobot{"a", "b"}, kHuman{"c"};

std::string posture(double h, const std::string& box_q = "[1, 0, 0, 0]", const std::string& extra = "") {
  return "  - height: " + std::to_string(h) + "\n    box: {position: [0, 0, " + std::to_string(h) +
         "], orientation: " + box_q + "}\n" +
         "    robot:\n      base: {position: [-0.5, 0, 0.6], orientation: [1, 0, 0, 0]}\n"
         "      joints: {a: 0.1, b: 0.2}\n"
         "    human:\n      base: {position: [0.5, 0, 0.9], orientation: [0, 0, 0, 1]}\n"
         "      joints: {c: 0.3" + extra + "}\n";
}

fs::path write(const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("ergolift_planned_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& text) {
  const fs::path p = write(text);
  try {
    (void)read_planned_postures(p.string(), kRobot, kHuman);
  } catch (const ergolift::InputError& e) {
    fs::remove(p);
    return e.what();
  }
  fs::remove(p);
  return "";
}

TEST(PlannedPostures, ReadsBothAgentsAndTheBox) {
  const fs::path p = write("format: ergolift-references-1\npostures:\n" + posture(0.35) + posture(0.45) + posture(0.55));
  const auto postures = read_planned_postures(p.string(), kRobot, kHuman);
  fs::remove(p);
  ASSERT_EQ(postures.size(), 3u);
  EXPECT_DOUBLE_EQ(postures[1].height, 0.45);
  EXPECT_DOUBLE_EQ(postures[1].p_box.z(), 0.45);
  EXPECT_DOUBLE_EQ(postures[2].robot.joints(1), 0.2);
  EXPECT_DOUBLE_EQ(postures[0].human.joints(0), 0.3);
  EXPECT_DOUBLE_EQ(postures[0].robot.p_IB.z(), 0.6);
  // [0, 0, 0, 1]: half a turn about z.
  EXPECT_NEAR(postures[0].human.R_IB(0, 0), -1.0, 1e-15);
}

TEST(PlannedPostures, BadInputIsOneLineNamingTheField) {
  EXPECT_NE(error_of("postures:\n" + posture(0.35)).find("postures: a list of at least 2 postures needed"),
            std::string::npos);
  EXPECT_NE(error_of("postures:\n" + posture(0.35) + posture(0.3)).find("postures[1].height: the heights must rise"),
            std::string::npos);
  EXPECT_NE(error_of("postures:\n" + posture(0.35) + posture(0.45) + posture(0.60))
                .find("postures[2].height: the heights must rise evenly"),
            std::string::npos);
  EXPECT_NE(error_of("postures:\n" + posture(0.35, "[1, 0, 0, 0.5]") + posture(0.45))
                .find("postures[0].box.orientation: not a unit quaternion"),
            std::string::npos);
  EXPECT_NE(error_of("postures:\n" + posture(0.35, "[1, 0, 0]") + posture(0.45))
                .find("postures[0].box.orientation: expected [w, x, y, z]"),
            std::string::npos);
  std::string no_joint = posture(0.45);
  no_joint.replace(no_joint.find("{c: 0.3"), 7, "{d: 0.3");
  EXPECT_NE(error_of("postures:\n" + posture(0.35) + no_joint).find("postures[1].human.joints: missing joint 'c'"),
            std::string::npos);
  std::string bad_value = posture(0.45);
  bad_value.replace(bad_value.find("a: 0.1"), 6, "a: x");
  EXPECT_NE(error_of("postures:\n" + posture(0.35) + bad_value).find("postures[1].robot.joints.a: expected a finite number, got 'x'"),
            std::string::npos);
  EXPECT_NE(error_of("postures: [1, 2]").find("postures[0]: expected a map"), std::string::npos);
  EXPECT_NE(error_of("postures: [{height: 0.3}, {height: 0.4}]").find("postures[0]: missing required key 'box'"),
            std::string::npos);
  EXPECT_NE(error_of("postures: [").find("malformed YAML"), std::string::npos);
  EXPECT_EQ(error_of("postures:\n" + posture(0.35) + posture(0.45)), "");  // valid
  // Every message is one line and names the file.
  const std::string e = error_of("postures:\n" + posture(0.35));
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_NE(e.find("ergolift_planned_"), std::string::npos);
}

// The planner plans the paper scenario at 0.35, 0.40 and 0.45 m; the closed loop then holds
// the box at its first posture for a second with every figure met, and the person's joint
// torques are lower than in the built-in squat's hold.
TEST(PlannedPostures, TheHoldAtThePlannersFirstPostureMeetsThePaperFigures) {
  const std::string scenario = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  const fs::path file = fs::temp_directory_path() / ("ergolift_plan_" + std::to_string(::getpid()) + ".yaml");
  std::vector<std::string> args{"ergolift-plan", "--scenario", scenario, "--heights", "0.35:0.45:3", "--out", file.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  ASSERT_EQ(ergolift::planner::run_plan(static_cast<int>(argv.size()), argv.data()), 0);

  ergolift::sim::SimOptions opt;
  opt.scenario = scenario;
  opt.duration = 1.0;
  opt.references_in = file.string();
  const ergolift::sim::SimReport planned = ergolift::sim::run_paper_simulation(opt);
  std::printf("%s", ergolift::sim::report_summary(planned).c_str());
  opt.references_in.clear();
  const ergolift::sim::SimReport squat = ergolift::sim::run_paper_simulation(opt);
  fs::remove(file);
  ASSERT_FALSE(planned.failed) << planned.failure;
  for (int a = 0; a < 3; ++a) EXPECT_LT(planned.position_error[a].max, 0.005) << "axis " << a;
  EXPECT_NEAR(planned.box_height[0], 0.35, 0.005);
  EXPECT_GE(planned.compression_min, 20.0);
  EXPECT_GE(planned.planned_compression_min, 20.0 - 1e-6);
  EXPECT_FALSE(planned.torque_limit_exceeded);
  EXPECT_GT(planned.cop_margin_min, 0.02);
  EXPECT_EQ(planned.qp_failed_ticks, 0);
  EXPECT_LT(planned.human_torque_rms, squat.human_torque_rms);
  std::printf("person's torque RMS: %.1f N m at the planned posture, %.1f N m in the built-in squat\n",
              planned.human_torque_rms, squat.human_torque_rms);
}

}  // namespace
