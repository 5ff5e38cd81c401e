// The drives section: the paper's default, and bad input rejected with one line naming
// the file, the line and the key or value.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "ergolift/platform/drives_config.hpp"

namespace {

using namespace ergolift;

const std::string kPaperDrives =
    std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
const std::string kPaper = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";

std::string read_text(const std::string& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kValid = R"(drives:
  loop_rate: 1000
  buses:
    - {name: arm, interface: can0, kind: canfd, bitrate: 1000000, data_bitrate: 5000000}
    - {name: leg, interface: can1, kind: can}
  joints:
    elbow: {bus: arm, node: 1, counts_per_revolution: 4096, gear_ratio: 100, rated_torque: 0.2}
    knee: {bus: leg, node: 2, counts_per_revolution: 4096, gear_ratio: 100, rated_torque: 0.2, sign: -1, offset: 0.5}
)";

TEST(DrivesConfig, ThePaperDefaultHasTheTwentyTwoJointsOnFiveCanFdBuses) {
  const auto r = platform::load_drives_config(kPaperDrives);
  ASSERT_TRUE(r.ok) << r.error;
  const auto& c = r.config;
  EXPECT_EQ(c.loop_rate, 1000.0);
  EXPECT_EQ(c.load_limit, 0.70);
  ASSERT_EQ(c.buses.size(), 5u);
  for (const auto& b : c.buses) {
    EXPECT_EQ(b.kind, can::pdo::BusKind::canfd);
    EXPECT_TRUE(b.pack_commands);
  }
  ASSERT_EQ(c.joints.size(), 22u);
  const char* names[] = {"torso_roll", "torso_yaw",
                         "l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow",
                         "r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow",
                         "l_hip_pitch", "l_hip_roll", "l_hip_yaw", "l_knee", "l_ankle_pitch",
                         "l_ankle_roll", "r_hip_pitch", "r_hip_roll", "r_hip_yaw", "r_knee",
                         "r_ankle_pitch", "r_ankle_roll"};
  for (std::size_t j = 0; j < 22; ++j) {
    EXPECT_EQ(c.joints[j].name, names[j]);
    EXPECT_TRUE(c.joints[j].scaling.valid());
  }
  can::MasterConfig<22, 5> mc;
  std::string error;
  EXPECT_TRUE(platform::make_master_config(c, mc, error)) << error;
  can::DriveMaster<22, 5> master;
  EXPECT_EQ(master.configure(mc), can::ConfigStatus::ok);
  can::MasterConfig<16, 5> too_small;
  EXPECT_FALSE(platform::make_master_config(c, too_small, error));
}

// Once merged into paper.yaml the section is checked against the robot's driven joints.
TEST(DrivesConfig, MergedIntoThePaperScenarioItMatchesTheDrivenJoints) {
  const std::string merged = read_text(kPaper) + "\n" + read_text(kPaperDrives);
  const auto r = platform::parse_drives_config(merged, "paper.yaml");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.config.joints.size(), 22u);
  EXPECT_EQ(r.config.loop_rate, 1000.0);  // agrees with parameters.control_period
  // A driven joint without a drive.
  std::string missing = merged;
  const std::size_t at = missing.find("    r_ankle_roll:  ");
  ASSERT_NE(at, std::string::npos);
  missing.erase(at, missing.find('\n', at) - at + 1);
  const auto m = platform::parse_drives_config(missing, "paper.yaml");
  EXPECT_FALSE(m.ok);
  EXPECT_NE(m.error.find("driven joint 'r_ankle_roll' has no drive"), std::string::npos) << m.error;
}

TEST(DrivesConfig, ValidSmallConfigWithDefaults) {
  const auto r = platform::parse_drives_config(kValid, "small.yaml");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.config.buses[0].data_bitrate, 5e6);
  EXPECT_TRUE(r.config.buses[0].pack_commands);   // default on CAN FD
  EXPECT_FALSE(r.config.buses[1].pack_commands);  // never on classic CAN
  EXPECT_EQ(r.config.buses[1].bitrate, 1e6);
  EXPECT_EQ(r.config.joints[1].scaling.sign, -1.0);
  EXPECT_EQ(r.config.joints[1].scaling.offset, 0.5);
  EXPECT_EQ(r.config.joints[0].scaling.sign, 1.0);
  EXPECT_DOUBLE_EQ(r.config.heartbeat_timeout, 0.15);
  EXPECT_EQ(r.config.buses[1].line, 5);
  EXPECT_EQ(r.config.joints[1].line, 8);
}

struct Bad {
  const char* from;
  const char* to;
  const char* expected;  // error starts with "small.yaml:<line>: " and contains this
  int line;
};

TEST(DrivesConfig, BadInputGivesOneLineWithFileLineAndKey) {
  const Bad cases[] = {
      {"  loop_rate: 1000", "  loop_rate: 1000\n  lop_rate: 3", "drives: unknown key 'lop_rate'", 3},
      {"kind: can}", "kind: can, colour: red}", "drives.buses[1]: unknown key 'colour'", 5},
      {"rated_torque: 0.2}", "rated_torque: 0.2, torque: 1}",
       "drives.joints.elbow: unknown key 'torque'", 7},
      {"kind: canfd", "kind: flexray", "drives.buses[0].kind: expected 'can' or 'canfd', got 'flexray'", 4},
      {"gear_ratio: 100, rated_torque: 0.2, sign", "gear_ratio: -3, rated_torque: 0.2, sign",
       "drives.joints.knee.gear_ratio: must be positive, got '-3'", 8},
      {"sign: -1", "sign: 2", "drives.joints.knee.sign: expected 1 or -1, got '2'", 8},
      {"knee: {bus: leg, node: 2", "knee: {bus: leg, node: 200",
       "drives.joints.knee.node: expected an integer in 1..127, got '200'", 8},
      {"knee: {bus: leg, node: 2", "knee: {bus: hand, node: 2", "no bus named 'hand'", 8},
      {"knee: {bus: leg, node: 2", "knee: {bus: arm, node: 1", "node 1 is already elbow's", 8},
      {"elbow: {bus: arm, node: 1, counts_per_revolution: 4096,", "elbow: {bus: arm, node: 1,",
       "drives.joints.elbow: missing required key 'counts_per_revolution'", 7},
      {"kind: can}", "kind: can, data_bitrate: 2000000}", "only a canfd bus has a data bitrate", 5},
      {"kind: can}", "kind: can, pack_commands: true}", "command packing needs a canfd bus", 5},
      {"  loop_rate: 1000", "  loop_rate: 1000\n  load_limit: 1.5", "drives.load_limit: a fraction", 3},
      {"  loop_rate: 1000", "  loop_rate: 1000\n  bit_stuffing: maybe",
       "expected 'worst_case' or 'none', got 'maybe'", 3},
      {"interface: can1", "interface: can0", "interface used by two buses: 'can0'", 5},
      {"data_bitrate: 5000000}", "data_bitrate: 5000000, packed_cob_id: 0x181}",
       "collides with a COB-ID of node 1 (elbow)", 4},
      {"  loop_rate: 1000", "  loop_rate: [1000", "YAML", 0},
  };
  for (const Bad& b : cases) {
    std::string text = kValid;
    const std::size_t at = text.find(b.from);
    ASSERT_NE(at, std::string::npos) << b.from;
    text.replace(at, std::string(b.from).size(), b.to);
    const auto r = platform::parse_drives_config(text, "small.yaml");
    EXPECT_FALSE(r.ok) << b.to;
    const std::string prefix =
        b.line > 0 ? "small.yaml:" + std::to_string(b.line) + ": " : std::string("small.yaml:");
    EXPECT_EQ(r.error.rfind(prefix, 0), 0u) << r.error;
    EXPECT_NE(r.error.find(b.expected), std::string::npos) << r.error;
    EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
  }
  const auto none = platform::parse_drives_config("name: x\n", "nodrives.yaml");
  EXPECT_FALSE(none.ok);
  EXPECT_NE(none.error.find("no 'drives' section"), std::string::npos) << none.error;
  const auto missing = platform::load_drives_config("/nonexistent/s.yaml");
  EXPECT_NE(missing.error.find("/nonexistent/s.yaml: cannot open"), std::string::npos);
}

}  // namespace
