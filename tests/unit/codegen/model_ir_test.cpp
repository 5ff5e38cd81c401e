// The model IR: what the generator makes of the project's and the reference URDFs.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ergolift/codegen/emitter.hpp"
#include "ergolift/contract/qp_sizes.hpp"
#include "ergolift/codegen/ir_builder.hpp"
#include "ergolift/scenario/scenario.hpp"

namespace fs = std::filesystem;
using namespace ergolift::codegen;
using namespace ergolift::scenario;

namespace {

const std::string kSource = ERGOLIFT_SOURCE_DIR;
const std::string kReference = ERGOLIFT_REFERENCE_DIR;

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Total mass as urdfdom reads it, summed independently of the IR.
double urdf_mass(const std::string& path) {
  const auto model = urdf::parseURDFFile(path);
  double m = 0.0;
  for (const auto& [name, link] : model->links_)
    if (link->inertial) m += link->inertial->mass;
  return m;
}

const ModelIR& agent(const std::vector<ModelIR>& irs, const std::string& name) {
  for (const auto& ir : irs)
    if (ir.name == name) return ir;
  throw std::runtime_error("no agent " + name);
}

TEST(ModelIr, PaperScenario) {
  const Scenario s = load_scenario(kSource + "/models/scenarios/paper.yaml");
  const auto irs = build_scenario_ir(s);
  const ModelIR& robot = agent(irs, "robot");
  EXPECT_EQ(robot.n_joints(), 22);
  EXPECT_EQ(robot.nv(), 28);
  EXPECT_EQ(robot.held_joints.size(), 10u);
  EXPECT_NEAR(robot.total_mass(), urdf_mass(robot.urdf_path), 1e-12);
  for (const char* f : {"root_link", "l_sole", "r_sole", "l_hand", "r_hand"})
    EXPECT_GE(robot.find_frame(f), 0) << f;
  // The velocity order is the scenario's driven_joints order.
  const AgentSpec* spec = s.find_agent("robot");
  for (int j = 0; j < robot.n_joints(); ++j)
    EXPECT_EQ(robot.bodies[j + 1].joint_name, spec->driven_joints[j]);

  const ModelIR& human = agent(irs, "human");
  EXPECT_EQ(human.n_joints(), 29);
  EXPECT_NEAR(human.total_mass(), urdf_mass(human.urdf_path), 1e-12);
  const ModelIR& box = agent(irs, "object");
  EXPECT_EQ(box.nv(), 6);
  EXPECT_NEAR(box.total_mass(), 4.0, 1e-12);
  EXPECT_EQ(s.contacts.size(), 8u);
  EXPECT_EQ(ergolift::control::qp_sizes(static_cast<int>(s.contacts.size())).variables, 48);
}

TEST(ModelIr, ReferenceModels) {
  const fs::path dir = fs::temp_directory_path() / ("ergolift_ir_ref_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "reference.yaml")
      << "agents:\n"
         "  robot:\n    urdf: " << kReference << "/models/iCubGazeboV3.urdf\n    base: root_link\n"
         "    driven_joints: [torso_roll, torso_yaw, l_shoulder_pitch, l_shoulder_roll,\n"
         "      l_shoulder_yaw, l_elbow, r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow,\n"
         "      l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll,\n"
         "      r_hip_pitch, r_hip_roll, r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll]\n"
         "    held_joints: {torso_pitch: -0.1589, neck_pitch: 0, neck_roll: 0, neck_yaw: 0,\n"
         "      l_wrist_prosup: 0, l_wrist_pitch: 0, l_wrist_yaw: 0, r_wrist_prosup: 0,\n"
         "      r_wrist_pitch: 0, r_wrist_yaw: 0}\n"
         "  human:\n    urdf: " << kReference << "/models/humanSubject03_48dof.urdf\n    base: Pelvis\n"
         "    driven_joints: [jL5S1_rotx, jL5S1_roty, jT9T8_rotx, jT9T8_roty, jT9T8_rotz,\n"
         "      jLeftShoulder_rotx, jLeftShoulder_roty, jLeftShoulder_rotz, jLeftElbow_roty,\n"
         "      jLeftElbow_rotz, jLeftWrist_rotx, jLeftWrist_rotz,\n"
         "      jRightShoulder_rotx, jRightShoulder_roty, jRightShoulder_rotz, jRightElbow_roty,\n"
         "      jRightElbow_rotz, jRightWrist_rotx, jRightWrist_rotz,\n"
         "      jLeftHip_rotx, jLeftHip_roty, jLeftHip_rotz, jLeftKnee_roty, jLeftAnkle_rotx,\n"
         "      jLeftAnkle_roty, jRightHip_rotx, jRightHip_roty, jRightHip_rotz, jRightKnee_roty,\n"
         "      jRightAnkle_rotx, jRightAnkle_roty]\n"
         "    held_joints: {jL4L3_rotx: 0, jL4L3_roty: 0, jL1T12_rotx: 0, jL1T12_roty: 0,\n"
         "      jT1C7_rotx: 0, jT1C7_roty: 0, jT1C7_rotz: 0, jC1Head_rotx: 0, jC1Head_roty: 0,\n"
         "      jLeftC7Shoulder_rotx: 0, jRightC7Shoulder_rotx: 0, jLeftBallFoot_roty: 0,\n"
         "      jRightBallFoot_roty: 0, jLeftKnee_rotz: 0, jRightKnee_rotz: 0,\n"
         "      jLeftAnkle_rotz: 0, jRightAnkle_rotz: 0}\n"
         "  object:\n    urdf: " << kReference << "/models/box.urdf\n    base: base_link\n";
  const auto irs = build_scenario_ir(load_scenario((dir / "reference.yaml").string()));
  fs::remove_all(dir);

  const ModelIR& robot = agent(irs, "robot");
  EXPECT_EQ(robot.n_joints(), 22);
  EXPECT_NEAR(robot.total_mass(), 52.467066, 1e-6);  // the reference README's figure
  const ModelIR& human = agent(irs, "human");
  EXPECT_EQ(human.n_joints(), 31);
  EXPECT_EQ(human.held_joints.size(), 17u);
  EXPECT_NEAR(human.total_mass(), urdf_mass(human.urdf_path), 1e-9);
  // The split spherical joints leave massless moving bodies between real segments.
  int massless = 0;
  for (const auto& b : human.bodies) massless += b.inertia.mass == 0.0;
  EXPECT_GT(massless, 0);
  for (const char* f : {"Pelvis", "LeftHand", "RightHand", "LeftFoot", "RightToe"})
    EXPECT_GE(human.find_frame(f), 0) << f;
  EXPECT_NEAR(agent(irs, "object").total_mass(), 2.13, 1e-9);
}

// A rotated inertial origin, a fixed child with mass, and a held joint.
TEST(ModelIr, InertiaRotationMergingAndHeldJoints) {
  const fs::path dir = fs::temp_directory_path() / ("ergolift_ir_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "arm.urdf") << R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><inertial><mass value="2"/>
    <inertia ixx="0.02" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="link1"><inertial><origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/><mass value="1"/>
    <inertia ixx="0.01" iyy="0.03" izz="0.035" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="weight"><inertial><mass value="0.5"/>
    <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="link2"><inertial><mass value="1"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/>
    <axis xyz="0 0 2"/><limit lower="-1" upper="1" velocity="2" effort="10"/></joint>
  <joint name="weld" type="fixed"><parent link="link1"/><child link="weight"/>
    <origin xyz="0.3 0 0"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="2" effort="10"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="link2"/><child link="tool"/>
    <origin xyz="0.2 0 0"/></joint>
</robot>
)";
  std::ofstream(dir / "s.yaml") << "agents:\n  robot:\n    urdf: arm.urdf\n    base: base\n"
                                   "    floating_base: false\n    driven_joints: [j1]\n"
                                   "    held_joints: {j2: 0.5}\n";
  const ModelIR ir = build_scenario_ir(load_scenario((dir / "s.yaml").string())).front();
  fs::remove_all(dir);

  ASSERT_EQ(ir.bodies.size(), 2u);  // link2 is welded to link1 by the held joint
  EXPECT_EQ(ir.nv(), 1);
  EXPECT_TRUE(ir.bodies[1].axis.isApprox(Eigen::Vector3d::UnitZ()));  // normalised
  const SpatialInertia& in = ir.bodies[1].inertia;
  EXPECT_DOUBLE_EQ(in.mass, 2.5);

  // Expected by hand: link1's inertia rotated by 90° about z (ixx and iyy swap), the
  // weight at x = 0.3, link2 at the held pose: x = 0.4 + 0 (its CoM is at its origin).
  const Eigen::Vector3d c = (1.0 * Eigen::Vector3d(0.1, 0, 0) + 0.5 * Eigen::Vector3d(0.3, 0, 0) +
                             1.0 * Eigen::Vector3d(0.4, 0, 0)) / 2.5;
  EXPECT_TRUE(in.p_BC.isApprox(c, 1e-12));
  auto steiner = [&](double m, const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = p - c;
    return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d I1 = Eigen::Vector3d(0.03, 0.01, 0.035).asDiagonal();
  const Eigen::Matrix3d I_expected = I1 + steiner(1.0, {0.1, 0, 0}) +
                                     0.001 * Eigen::Matrix3d::Identity() + steiner(0.5, {0.3, 0, 0}) +
                                     0.01 * Eigen::Matrix3d::Identity() + steiner(1.0, {0.4, 0, 0});
  EXPECT_TRUE(in.I_C.isApprox(I_expected, 1e-12)) << in.I_C << "\n" << I_expected;

  // The tool frame moved with the held joint: rotated by 0.5 rad about z at x = 0.4.
  const Frame& tool = ir.frames[ir.find_frame("tool")];
  EXPECT_EQ(tool.body, 1);
  const Eigen::Vector3d p_expected(0.4 + 0.2 * std::cos(0.5), 0.2 * std::sin(0.5), 0);
  EXPECT_TRUE(tool.X_BF.translation().isApprox(p_expected, 1e-12));
  EXPECT_EQ(ir.held_joints.size(), 1u);
}

TEST(Emitter, DeterministicAndExact) {
  const Scenario s = load_scenario(kSource + "/models/scenarios/paper.yaml");
  const auto irs = build_scenario_ir(s);
  const GeneratedFiles a = emit_scenario(s, irs, "paper");
  const GeneratedFiles b = emit_scenario(s, build_scenario_ir(load_scenario(s.path)), "paper");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.size(), 3u + 2u);  // a model per agent, scenario.hpp, parameters.hpp
}

TEST(Emitter, BinaryOutputIsByteIdenticalAcrossRuns) {
  const fs::path dir = fs::temp_directory_path() / ("ergolift_emit_" + std::to_string(::getpid()));
  const std::string scenario = kSource + "/models/scenarios/paper.yaml";
  for (const char* run : {"a", "b"}) {
    const std::string cmd = std::string(ERGOLIFT_CODEGEN_BIN) + " " + scenario + " -o " +
                            (dir / run).string() + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
  }
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "a")) {
    if (!e.is_regular_file()) continue;
    const fs::path other = dir / "b" / fs::relative(e.path(), dir / "a");
    EXPECT_EQ(read(e.path()), read(other)) << e.path();
    ++files;
  }
  EXPECT_EQ(files, 5);  // a model per agent, scenario.hpp, parameters.hpp
  fs::remove_all(dir);
}

TEST(Identifier, SanitisesNames) {
  EXPECT_EQ(identifier("l_sole"), "l_sole");
  EXPECT_EQ(identifier("3d-camera"), "_3d_camera");
  EXPECT_EQ(identifier("class"), "class_");
}

}  // namespace
