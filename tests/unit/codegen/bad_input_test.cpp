// ergolift-codegen on bad input: one clear line naming the file and the element, an exit
// code other than zero, and no output at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

namespace fs = std::filesystem;

namespace {

const std::string kCodegen = ERGOLIFT_CODEGEN_BIN;

// A two-link arm: base, one revolute joint, a fixed tool frame.
std::string arm_urdf(const std::string& link1_inertia =
                         R"(<inertia ixx="0.01" iyy="0.01" izz="0.005" ixy="0" ixz="0" iyz="0"/>)",
                     const std::string& extra = "") {
  return R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><inertial><mass value="2"/>
    <inertia ixx="0.02" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="link1"><inertial><origin xyz="0 0 0.2"/><mass value="1"/>)" +
         link1_inertia + R"(</inertial></link>
  <link name="tool"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="2" effort="10"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="link1"/><child link="tool"/>
    <origin xyz="0 0 0.4"/></joint>)" +
         extra + "\n</robot>\n";
}

std::string arm_scenario(const std::string& agent_extra = "", const std::string& top_extra = "",
                         const std::string& driven = "[shoulder]") {
  return "agents:\n  robot:\n    urdf: arm.urdf\n    base: base\n    driven_joints: " + driven +
         "\n" + agent_extra + top_extra;
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ergolift_codegen_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }

  // Runs the generator; returns its exit code and keeps its stderr.
  int run(const std::string& scenario = "scenario.yaml") {
    const std::string cmd = kCodegen + " " + (dir_ / scenario).string() + " -o " +
                            (dir_ / "out").string() + " 2> " + (dir_ / "stderr").string() +
                            " > /dev/null";
    const int status = std::system(cmd.c_str());
    std::ifstream f(dir_ / "stderr");
    std::stringstream s;
    s << f.rdbuf();
    stderr_ = s.str();
    return WEXITSTATUS(status);
  }

  // The common contract of every bad input, plus what the line must mention.
  void expect_one_line_error(std::initializer_list<std::string> mentions) {
    EXPECT_NE(run(), 0);
    ASSERT_FALSE(stderr_.empty());
    EXPECT_EQ(stderr_.find('\n'), stderr_.size() - 1) << "more than one line: " << stderr_;
    for (const auto& m : mentions)
      EXPECT_NE(stderr_.find(m), std::string::npos) << "'" << m << "' missing in: " << stderr_;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "partial output written";
  }

  fs::path dir_;
  std::string stderr_;
};

TEST_F(BadInput, ValidArmGenerates) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml", arm_scenario());
  EXPECT_EQ(run(), 0) << stderr_;
  EXPECT_TRUE(fs::exists(dir_ / "out/ergolift/gen/scenario/robot/model.hpp"));
}

TEST_F(BadInput, MissingScenarioFile) {
  expect_one_line_error({"scenario.yaml", "cannot open"});
}

TEST_F(BadInput, MalformedYaml) {
  write("scenario.yaml", "agents: {robot: [urdf: \n");
  expect_one_line_error({"scenario.yaml", "malformed YAML"});
}

TEST_F(BadInput, MissingUrdfFile) {
  write("scenario.yaml", arm_scenario());
  expect_one_line_error({"scenario.yaml", "agents.robot.urdf", "arm.urdf"});
}

// A name longer than the file system takes (found by the scenario fuzzer: the file system's
// exception escaped the reader).
TEST_F(BadInput, UrdfPathTooLongForTheFileSystem) {
  write("scenario.yaml", "agents:\n  robot:\n    urdf: " + std::string(5000, 'u') + ".urdf\n    base: base\n");
  expect_one_line_error({"scenario.yaml:3:", "agents.robot.urdf", "File name too long"});
}

TEST_F(BadInput, MalformedUrdf) {
  write("arm.urdf", "<robot name=\"arm\"><link name=\"base\"></robot");
  write("scenario.yaml", arm_scenario());
  expect_one_line_error({"arm.urdf", "not a valid URDF"});
}

TEST_F(BadInput, UnknownJointInScenario) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml", arm_scenario("", "", "[shoulder, elbow]"));
  expect_one_line_error({"arm.urdf", "driven joint 'elbow'"});
}

TEST_F(BadInput, UnknownFrameInContact) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml",
        arm_scenario("", "contacts:\n  - {name: c, type: foot, agent: robot, frame: nowhere}\n"));
  expect_one_line_error({"scenario.yaml", "contacts.c", "'nowhere'"});
}

TEST_F(BadInput, UnknownGraspHold) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml",
        arm_scenario("", "  object:\n    urdf: arm.urdf\n    base: base\n    driven_joints: [shoulder]\n"
                         "contacts:\n  - {name: g, type: grasp, agent: robot, frame: tool,\n"
                         "     object: {agent: object, frame: tool}, hold: loose}\n"));
  expect_one_line_error({"scenario.yaml", "contacts[0].hold", "expected rigid or point", "'loose'"});
}

TEST_F(BadInput, HoldOnAFoot) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml",
        arm_scenario("", "contacts:\n  - {name: c, type: foot, agent: robot, frame: tool, hold: point}\n"));
  expect_one_line_error({"scenario.yaml", "contacts[0].hold", "only a grasp"});
}

TEST_F(BadInput, JointNeitherDrivenNorHeld) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml", arm_scenario("", "", "[]"));
  expect_one_line_error({"arm.urdf", "joint 'shoulder'", "neither"});
}

TEST_F(BadInput, ClosedKinematicLoop) {
  // A second joint gives link1 a second parent: a loop URDF cannot express as a tree.
  write("arm.urdf", arm_urdf(R"(<inertia ixx="0.01" iyy="0.01" izz="0.005" ixy="0" ixz="0" iyz="0"/>)",
                             R"(<joint name="loop" type="fixed"><parent link="tool"/><child link="link1"/></joint>)"));
  write("scenario.yaml", arm_scenario());
  expect_one_line_error({"arm.urdf", "link 'link1'", "closed kinematic loop"});
}

TEST_F(BadInput, InertiaNotPositiveDefinite) {
  write("arm.urdf", arm_urdf(R"(<inertia ixx="0.01" iyy="-0.01" izz="0.005" ixy="0" ixz="0" iyz="0"/>)"));
  write("scenario.yaml", arm_scenario());
  expect_one_line_error({"arm.urdf", "link 'link1'", "positive definite"});
}

TEST_F(BadInput, InertiaBreaksTriangleInequality) {
  write("arm.urdf", arm_urdf(R"(<inertia ixx="0.01" iyy="0.01" izz="0.05" ixy="0" ixz="0" iyz="0"/>)"));
  write("scenario.yaml", arm_scenario());
  expect_one_line_error({"arm.urdf", "link 'link1'", "triangle inequality"});
}

// urdfdom reads "1,5" as 1 and "heavy", "nan" or "0.0l" as a massless link or a zero
// inertia, and would have the generator bake those dynamics: the text is checked itself.
class MalformedNumber : public BadInput,
                        public ::testing::WithParamInterface<std::tuple<std::string, std::string, std::string>> {};

TEST_P(MalformedNumber, NamesTheFileLineElementAndValue) {
  const auto& [from, to, value] = GetParam();
  std::string urdf = arm_urdf();
  const std::size_t at = urdf.find(from);
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, from.size(), to);
  write("arm.urdf", urdf);
  write("scenario.yaml", arm_scenario());
  const std::string line = std::to_string(1 + std::count(urdf.begin(), urdf.begin() + at, '\n'));
  expect_one_line_error({"arm.urdf:" + line + ":", "\"" + value + "\"", "link 'link1'"});
}

INSTANTIATE_TEST_SUITE_P(
    Urdf, MalformedNumber,
    ::testing::Values(std::tuple<std::string, std::string, std::string>{R"(<mass value="1"/>)", R"(<mass value="1,5"/>)", R"(1,5)"},
                      std::tuple<std::string, std::string, std::string>{R"(<mass value="1"/>)", R"(<mass value="nan"/>)", R"(nan)"},
                      std::tuple<std::string, std::string, std::string>{R"(<mass value="1"/>)", R"(<mass value="heavy"/>)", R"(heavy)"},
                      std::tuple<std::string, std::string, std::string>{R"(<mass value="1"/>)", R"(<mass value="0x10"/>)", R"(0x10)"},
                      std::tuple<std::string, std::string, std::string>{R"(<mass value="1"/>)", R"(<mass value=""/>)", R"()"},
                      std::tuple<std::string, std::string, std::string>{R"(ixx="0.01" iyy="0.01" izz="0.005")", R"(ixx="0.0l" iyy="0.01" izz="0.005")", R"(0.0l)"},
                      std::tuple<std::string, std::string, std::string>{R"(<origin xyz="0 0 0.2"/>)", R"(<origin xyz="0 nan 0.2"/>)", R"(0 nan 0.2)"},
                      std::tuple<std::string, std::string, std::string>{R"(<origin xyz="0 0 0.2"/>)", R"(<origin xyz="0 0"/>)", R"(0 0)"},
                      std::tuple<std::string, std::string, std::string>{R"(<origin xyz="0 0 0.2"/>)", R"(<origin xyz="0 0 1e999"/>)", R"(0 0 1e999)"}));

TEST_F(BadInput, MalformedJointNumberNamesTheJoint) {
  std::string urdf = arm_urdf();
  const std::string from = R"(effort="10")";
  urdf.replace(urdf.find(from), from.size(), R"(effort="ten")");
  write("arm.urdf", urdf);
  write("scenario.yaml", arm_scenario());
  expect_one_line_error({"arm.urdf:", "<limit effort=\"ten\">", "joint 'shoulder'", "'ten' is not a number"});
}

TEST_F(BadInput, MissingRequiredKey) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml", "agents:\n  robot:\n    urdf: arm.urdf\n    driven_joints: [shoulder]\n");
  expect_one_line_error({"scenario.yaml", "agents.robot", "'base'"});
}

TEST_F(BadInput, UnknownKey) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml", arm_scenario("    colour: red\n"));
  expect_one_line_error({"scenario.yaml", "agents.robot", "unknown key 'colour'"});
}

TEST_F(BadInput, UnknownParameter) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml", arm_scenario("", "parameters:\n  advancement_gian: 3\n"));
  expect_one_line_error({"scenario.yaml", "parameters", "'advancement_gian'"});
}

TEST_F(BadInput, ParameterOfWrongSize) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml", arm_scenario("", "parameters:\n  object_pose_kp: [1, 2]\n"));
  expect_one_line_error({"scenario.yaml", "parameters.object_pose_kp", "expected 6"});
}

TEST_F(BadInput, NotANumber) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml", arm_scenario("    held_joints: {}\n", "gravity: [0, 0, down]\n"));
  expect_one_line_error({"scenario.yaml", "gravity", "'down'"});
}

TEST_F(BadInput, GravityBeyondAnyPlanet) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml", arm_scenario("    held_joints: {}\n", "gravity: [0, 0, -1e300]\n"));
  expect_one_line_error({"scenario.yaml", "gravity", "beyond 100"});
}

TEST_F(BadInput, MassWithoutInertia) {
  // A moving link with nothing below it: its joint moves no mass.
  write("arm.urdf", R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><inertial><mass value="2"/>
    <inertia ixx="0.02" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="link1"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="link1"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="2" effort="10"/></joint>
</robot>
)");
  write("scenario.yaml", arm_scenario());
  expect_one_line_error({"arm.urdf", "joint 'shoulder'", "moves no mass"});
}

TEST_F(BadInput, FloatingBaseNotRoot) {
  write("arm.urdf", arm_urdf());
  write("scenario.yaml", "agents:\n  robot:\n    urdf: arm.urdf\n    base: link1\n    driven_joints: []\n");
  expect_one_line_error({"arm.urdf", "base link 'link1'", "root"});
}

}  // namespace
