#pragma once
// The `drives:` section of a scenario: CAN buses, the drive of each joint and its scaling.
// Format: firmware/platform/README.md. Setup code: allocates, never throws (yaml-cpp's
// exceptions are caught and turned into the one-line error).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ergolift/can/drive_master.hpp"
#include "ergolift/can/pdo.hpp"
#include "ergolift/can/scaling.hpp"

namespace ergolift::platform {

enum class BitStuffing : std::uint8_t {
  worst_case = 0,  // one stuff bit every 4 bits of the stuffed fields (the bound)
  none = 1,        // no dynamic stuff bits (the nominal frame length)
};

struct BusConfig {
  std::string name;
  std::string interface;  // SocketCAN interface, or the channel name in logs
  can::pdo::BusKind kind = can::pdo::BusKind::canfd;
  double bitrate = 1'000'000.0;       // nominal (arbitration) bit/s
  double data_bitrate = 5'000'000.0;  // CAN FD data phase bit/s (ignored for classic CAN)
  bool pack_commands = true;          // CAN FD: one command frame for the whole bus
  std::uint32_t packed_cob_id = can::pdo::kDefaultPackedCommandCobId;
  int line = 0;  // where it is declared, for messages
};

struct JointDriveConfig {
  std::string name;
  std::size_t bus = 0;  // index in DrivesConfig::buses
  std::uint8_t node = 0;
  can::JointScaling scaling{};
  int line = 0;
};

struct DrivesConfig {
  std::string path;
  int line = 0;
  double loop_rate = 1000.0;   // Hz: SYNC and PDO rate
  double load_limit = 0.70;    // largest accepted bus load (fraction of the cycle)
  BitStuffing bit_stuffing = BitStuffing::worst_case;
  double heartbeat_period = 0.05;   // s, the drives' producer heartbeat time
  double heartbeat_timeout = 0.15;  // s, the master's consumer timeout
  std::uint32_t feedback_timeout_cycles = 3;
  std::vector<BusConfig> buses;
  std::vector<JointDriveConfig> joints;  // in the robot's driven-joint order when known
};

struct DrivesConfigResult {
  bool ok = false;
  DrivesConfig config;
  std::string error;  // "<file>:<line>: <field>: <message>" when !ok
};

// Reads the `drives:` section of a scenario (or of a file holding only that section).
// When the file also lists agents.robot.driven_joints, every driven joint must have a
// drive and every drive a driven joint, and the joints are ordered as driven_joints.
// Without loop_rate, 1/parameters.control_period is used when present, else 1000 Hz.
DrivesConfigResult load_drives_config(const std::string& path);
DrivesConfigResult parse_drives_config(const std::string& yaml_text, const std::string& path);

// `config` with its joints in the order of `joints` (the controller's driven joints). False
// and a one-line error naming the file and the joint when a joint has no drive.
bool order_drives(const DrivesConfig& config, const std::vector<std::string>& joints,
                  DrivesConfig& ordered, std::string& error);

// The master's fixed-size configuration. False and a one-line error when it does not fit.
template <std::size_t MaxJoints, std::size_t MaxBuses>
bool make_master_config(const DrivesConfig& d, can::MasterConfig<MaxJoints, MaxBuses>& out,
                        std::string& error) {
  if (d.joints.size() > MaxJoints || d.buses.size() > MaxBuses) {
    error = d.path + ": drives: " + std::to_string(d.joints.size()) + " joints on " +
            std::to_string(d.buses.size()) + " buses exceed the master's " +
            std::to_string(MaxJoints) + " joints and " + std::to_string(MaxBuses) + " buses";
    return false;
  }
  out = can::MasterConfig<MaxJoints, MaxBuses>{};
  out.bus_count = d.buses.size();
  for (std::size_t b = 0; b < d.buses.size(); ++b) {
    out.buses[b].kind = d.buses[b].kind;
    out.buses[b].pack_commands = d.buses[b].pack_commands;
    out.buses[b].packed_cob_id = d.buses[b].packed_cob_id;
  }
  out.joint_count = d.joints.size();
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    out.joints[j].bus = static_cast<std::uint8_t>(d.joints[j].bus);
    out.joints[j].node = d.joints[j].node;
    out.joints[j].scaling = d.joints[j].scaling;
  }
  out.feedback_timeout_cycles = d.feedback_timeout_cycles;
  out.heartbeat_timeout_ns = static_cast<std::int64_t>(d.heartbeat_timeout * 1e9);
  return true;
}

}  // namespace ergolift::platform
