// scenario::read_references: the postures trajectory advancement moves between, from the
// planner's references file (host/planner/README.md); every bad file is one error line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include "ergolift/scenario/scenario.hpp"
#include "ergolift/scenario/references.hpp"

namespace {

namespace fs = std::filesystem;
using ergolift::scenario::read_references;

const std::vector<std::string_view> kJoints = {"l_elbow", "r_elbow"};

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
  const auto postures = read_references(p.string(), kJoints);
  ASSERT_EQ(postures.size(), 2u);
  EXPECT_DOUBLE_EQ(postures[0].height, 0.35);
  EXPECT_DOUBLE_EQ(postures[0].robot_joints(0), 0.4);
  EXPECT_DOUBLE_EQ(postures[0].robot_joints(1), 0.5);
  EXPECT_DOUBLE_EQ(postures[1].robot_joints(0), 1.25);
  EXPECT_DOUBLE_EQ(postures[1].robot_joints(1), 1.5);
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
      {"postures:\n  - height: 0.35\n", ":2: postures[0].robot.joints: missing map"},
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
      (void)read_references(p.string(), kJoints);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const ergolift::InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(p.string() + c.message, 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  try {
    (void)read_references("/nonexistent/references.yaml", kJoints);
    ADD_FAILURE() << "accepted a missing file";
  } catch (const ergolift::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/references.yaml: cannot open the references file");
  }
  fs::remove_all(fs::temp_directory_path() / ("ergolift_refs_" + std::to_string(::getpid())));
}

}  // namespace
