// The references file (scenario/references.hpp): the postures trajectory advancement moves
// between (format: host/planner/README.md). Every bad file is one error line; what the writer
// writes, the reader reads back to the last bit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include <Eigen/Geometry>

#include "ergolift/scenario/scenario.hpp"
#include "ergolift/scenario/references.hpp"

namespace {

namespace fs = std::filesystem;
using ergolift::scenario::read_references;
using ergolift::scenario::read_robot_postures;
using ergolift::scenario::References;
using ergolift::scenario::ReferencesRequest;

const std::vector<std::string_view> kJoints = {"l_elbow", "r_elbow"};

ReferencesRequest robot_request() {
  ReferencesRequest request;
  request.robot_joints = kJoints;
  return request;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("ergolift_refs_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

TEST(References, ReadsThePosturesInTheControllersJointOrder) {
  const fs::path p = write("good.yaml",
                           "postures:\n"
                           "  - height: 0.35\n"
                           "    robot: {joints: {r_elbow: 0.5, l_elbow: 0.4, neck_pitch: 0.1}}\n"
                           "  - height: 0.75\n"
                           "    robot: {joints: {l_elbow: 1.25, r_elbow: 1.5}}\n");
  const auto postures = read_references(p.string(), robot_request()).postures;
  ASSERT_EQ(postures.size(), 2u);
  EXPECT_DOUBLE_EQ(postures[0].height, 0.35);
  EXPECT_DOUBLE_EQ(postures[0].robot.joints(0), 0.4);
  EXPECT_DOUBLE_EQ(postures[0].robot.joints(1), 0.5);
  EXPECT_DOUBLE_EQ(postures[1].robot.joints(0), 1.25);
  EXPECT_DOUBLE_EQ(postures[1].robot.joints(1), 1.5);
  const auto robot = read_robot_postures(p.string(), kJoints);
  ASSERT_EQ(robot.size(), 2u);
  EXPECT_EQ(robot[1], postures[1].robot.joints);
}

TEST(References, EveryBadFileIsOneLineNamingTheFileTheFieldAndTheValue) {
  struct Case {
    const char* text;
    const char* message;  // expected after "<file>"
  };
  const Case cases[] = {
      {"postures: [", ":1: malformed YAML"},
      {"- 1\n- 2\n", ":1: (top level): expected a map"},
      {"other: 1\n", ":1: postures: missing or empty list"},
      {"postures: []\n", ":1: postures: missing or empty list"},
      {"postures:\n  - 3\n", ":2: postures[0]: expected a map"},
      {"postures:\n  - height: 0.35\n", ":2: postures[0]: missing required key 'robot'"},
      {"postures:\n  - robot: {base: 1}\n", ":2: postures[0].robot: missing required key 'joints'"},
      {"format: ergolift-references-0\npostures:\n  - robot: {joints: {l_elbow: 0.4, r_elbow: 1}}\n",
       ":1: format: expected 'ergolift-references-1', got 'ergolift-references-0'"},
      {"postures:\n  - robot: {joints: {l_elbow: 0.4}}\n",
       ":2: postures[0].robot.joints: missing joint 'r_elbow'"},
      {"postures:\n  - robot: {joints: {l_elbow: 0.4, r_elbow: abc}}\n",
       ":2: postures[0].robot.joints.r_elbow: expected a finite number, got 'abc'"},
      {"postures:\n  - height: .nan\n    robot: {joints: {l_elbow: 0.4, r_elbow: 1}}\n",
       ":2: postures[0].height: expected a finite number, got '.nan'"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const fs::path p = write("bad" + std::to_string(k++) + ".yaml", c.text);
    try {
      (void)read_references(p.string(), robot_request());
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const ergolift::InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(p.string() + c.message, 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  try {
    (void)read_references("/nonexistent/references.yaml", robot_request());
    ADD_FAILURE() << "accepted a missing file";
  } catch (const ergolift::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/references.yaml: cannot open the references file");
  }
  fs::remove_all(fs::temp_directory_path() / ("ergolift_refs_" + std::to_string(::getpid())));
}

// The `scenario:` key names the scenario the postures were planned for: a reader of other
// kernels refuses the file on that line, and a reader that names none, or the same, takes it.
TEST(References, AFilePlannedForAnotherScenarioIsRefused) {
  const fs::path p = write("other_scenario.yaml",
                           "format: ergolift-references-1\n"
                           "scenario: icub3\n"
                           "postures:\n"
                           "  - robot: {joints: {l_elbow: 0.4, r_elbow: 1}}\n");
  try {
    (void)read_robot_postures(p.string(), kJoints, "paper");
    ADD_FAILURE() << "accepted postures planned for another scenario";
  } catch (const ergolift::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              p.string() + ":2: scenario: planned for scenario 'icub3', these kernels are of 'paper'");
  }
  EXPECT_EQ(read_robot_postures(p.string(), kJoints, "icub3").size(), 1u);
  EXPECT_EQ(read_robot_postures(p.string(), kJoints).size(), 1u);
  fs::remove_all(fs::temp_directory_path() / ("ergolift_refs_" + std::to_string(::getpid())));
}

// A whole posture as `ergolift plan` writes it: read back with poses and the person, every
// number is the one written (17 significant digits), the orientations to rounding.
References whole_references() {
  References refs;
  refs.scenario = "paper";
  refs.scenario_file = "/models/paper.yaml";
  refs.torque_weights = {{1.0, 10.0}};
  refs.poses = true;
  refs.robot_joints = {"l_elbow", "r_elbow"};
  refs.human_joints = {"lumbar_pitch"};
  for (int k = 0; k < 3; ++k) {
    ergolift::scenario::ReferencePosture p;
    p.height = 0.35 + 0.2 * k;
    p.cost = 15283.125 + k;
    p.residual = 7.4e-10;
    p.p_box = {0.1, -0.2 / 3.0, p.height};
    p.R_box = Eigen::AngleAxisd(0.3 + k, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    p.robot.p_IB = {-0.5, 0.0, 0.6 - 0.1 * k};
    p.robot.R_IB = Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.robot.joints = Eigen::Vector2d(0.1 * k + 1.0 / 3.0, -1e-17);
    p.robot.torques = Eigen::Vector2d(3.5, -2.25);
    p.human.p_IB = {0.5, 0.0, 0.9};
    p.human.joints = Eigen::Matrix<double, 1, 1>(0.7 * k);
    p.contacts.push_back({"robot_left_hand", p.p_box, p.R_box, Eigen::Matrix<double, 6, 1>::Constant(2.0)});
    refs.postures.push_back(p);
  }
  return refs;
}

TEST(References, WhatTheWriterWritesTheReaderReadsBackExactly) {
  const References written = whole_references();
  const fs::path p = fs::temp_directory_path() / ("ergolift_refs_rt_" + std::to_string(::getpid()) + ".yaml");
  ergolift::scenario::write_references(p.string(), written);
  const std::vector<std::string_view> robot = {"l_elbow", "r_elbow"}, human = {"lumbar_pitch"};
  ReferencesRequest request{robot, human, true, 3, true, {}};
  const References read = read_references(p.string(), request);
  EXPECT_EQ(read.scenario, "paper");
  EXPECT_EQ(read.scenario_file, "/models/paper.yaml");
  ASSERT_EQ(read.postures.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto &w = written.postures[k], &r = read.postures[k];
    EXPECT_EQ(r.height, w.height);
    EXPECT_EQ(r.p_box, w.p_box);
    EXPECT_LT((r.R_box - w.R_box).norm(), 1e-15);
    EXPECT_EQ(r.robot.p_IB, w.robot.p_IB);
    EXPECT_LT((r.robot.R_IB - w.robot.R_IB).norm(), 1e-15);
    EXPECT_EQ(r.robot.joints, w.robot.joints);
    EXPECT_EQ(r.human.p_IB, w.human.p_IB);
    EXPECT_EQ(r.human.joints, w.human.joints);
  }
  // Heights that do not rise evenly are refused where a path of even nodes is asked for.
  References uneven = written;
  uneven.postures[2].height = 0.9;
  ergolift::scenario::write_references(p.string(), uneven);
  try {
    (void)read_references(p.string(), request);
    ADD_FAILURE() << "accepted uneven heights";
  } catch (const ergolift::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("postures[2].height: the heights must rise evenly"), std::string::npos)
        << e.what();
  }
  fs::remove(p);
}

TEST(References, TheRobotsJointsAloneRoundTripAndFailAWriteWithoutAFile) {
  const std::vector<Eigen::VectorXd> postures = {Eigen::Vector2d(0.1, 1.0 / 7.0), Eigen::Vector2d(-2.5, 1e-300)};
  const fs::path p = fs::temp_directory_path() / ("ergolift_refs_robot_" + std::to_string(::getpid()) + ".yaml");
  ergolift::scenario::write_references(p.string(), ergolift::scenario::robot_references({"l_elbow", "r_elbow"}, postures));
  EXPECT_EQ(read_robot_postures(p.string(), kJoints), postures);
  fs::remove(p);
  try {
    ergolift::scenario::write_references("/nonexistent/dir/references.yaml",
                                         ergolift::scenario::robot_references({"l_elbow"}, {}));
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const ergolift::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/references.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
