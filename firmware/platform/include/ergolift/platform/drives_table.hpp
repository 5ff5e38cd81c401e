#pragma once
// The drives' table compiled into the robot program: the scenario's `drives:` section as
// constexpr data, emitted at build time by `ergolift-can-plan --emit-header` (after its
// bus-plan check passed) into ergolift/gen/<name>/drives.hpp, so that ergolift-rt reads no
// scenario file. drives_config() turns it into the DrivesConfig the loop is set up with.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "ergolift/can/pdo.hpp"
#include "ergolift/can/scaling.hpp"
#include "ergolift/platform/drives_config.hpp"

namespace ergolift::platform {

struct BusEntry {
  std::string_view name;
  std::string_view interface;
  can::pdo::BusKind kind;
  double bitrate;
  double data_bitrate;
  bool pack_commands;
  std::uint32_t packed_cob_id;
};

struct JointDriveEntry {
  std::string_view name;
  std::size_t bus;
  std::uint8_t node;
  can::JointScaling scaling;
};

template <std::size_t NBuses, std::size_t NJoints>
struct DrivesTable {
  std::string_view source;  // the scenario file it was emitted from (its name only)
  double loop_rate;
  double load_limit;
  BitStuffing bit_stuffing;
  double heartbeat_period;
  double heartbeat_timeout;
  std::uint32_t feedback_timeout_cycles;
  std::array<BusEntry, NBuses> buses;
  std::array<JointDriveEntry, NJoints> joints;  // in the robot's driven-joint order
};

template <std::size_t NBuses, std::size_t NJoints>
DrivesConfig drives_config(const DrivesTable<NBuses, NJoints>& t) {
  DrivesConfig c;
  c.path = std::string(t.source);
  c.loop_rate = t.loop_rate;
  c.load_limit = t.load_limit;
  c.bit_stuffing = t.bit_stuffing;
  c.heartbeat_period = t.heartbeat_period;
  c.heartbeat_timeout = t.heartbeat_timeout;
  c.feedback_timeout_cycles = t.feedback_timeout_cycles;
  for (const BusEntry& b : t.buses)
    c.buses.push_back({std::string(b.name), std::string(b.interface), b.kind, b.bitrate,
                       b.data_bitrate, b.pack_commands, b.packed_cob_id, 0});
  for (const JointDriveEntry& j : t.joints)
    c.joints.push_back({std::string(j.name), j.bus, j.node, j.scaling, 0});
  return c;
}

// The header text of `config` as a DrivesTable named `Drives::table` in namespace
// ergolift::gen::<name> (drives_table_emitter.cpp).
std::string emit_drives_header(const DrivesConfig& config, const std::string& name,
                               const std::string& source);

}  // namespace ergolift::platform
