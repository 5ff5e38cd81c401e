#include "ergolift/platform/drives_config.hpp"

#include "ergolift/yaml/field_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace ergolift::platform {
namespace {

// One error message, thrown inside this file only and returned as text.
struct Failure {
  std::string message;
};

// The drives section's field types on top of the shared one-line errors.
class Reader : public yaml::FieldReader<Failure> {
 public:
  using FieldReader::FieldReader;

  double positive(const YAML::Node& node, const std::string& field) const {
    const double v = number(node, field);
    if (v <= 0.0) fail(node, field, "must be positive, got '" + node.Scalar() + "'");
    return v;
  }
  long long integer(const YAML::Node& node, const std::string& field, long long lo,
                    long long hi) const {
    long long exact = 0;
    if (node.IsScalar() && YAML::convert<long long>::decode(node, exact)) {  // also 0x hex
      if (exact < lo || exact > hi)
        fail(node, field, "expected an integer in " + std::to_string(lo) + ".." +
                              std::to_string(hi) + ", got '" + node.Scalar() + "'");
      return exact;
    }
    const double v = number(node, field);
    if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
      fail(node, field, "expected an integer in " + std::to_string(lo) + ".." +
                            std::to_string(hi) + ", got '" + node.Scalar() + "'");
    return static_cast<long long>(v);
  }
};

void read_bus(const Reader& r, const YAML::Node& node, const std::string& field, BusConfig& b) {
  r.only_keys(node, field,
              {"name", "interface", "kind", "bitrate", "data_bitrate", "pack_commands",
               "packed_cob_id"});
  b.line = r.line(node);
  b.name = r.text(r.required(node, field, "name"), field + ".name");
  b.interface = r.text(r.required(node, field, "interface"), field + ".interface");
  const YAML::Node kind = r.required(node, field, "kind");
  const std::string k = r.text(kind, field + ".kind");
  if (k == "can") b.kind = can::pdo::BusKind::can;
  else if (k == "canfd") b.kind = can::pdo::BusKind::canfd;
  else r.fail(kind, field + ".kind", "expected 'can' or 'canfd', got '" + k + "'");
  const bool fd = b.kind == can::pdo::BusKind::canfd;
  b.bitrate = node["bitrate"] ? r.positive(node["bitrate"], field + ".bitrate") : 1'000'000.0;
  if (b.bitrate > 1'000'000.0)
    r.fail(node["bitrate"], field + ".bitrate",
           "nominal bitrate above 1 Mbit/s, got '" + node["bitrate"].Scalar() + "'");
  if (node["data_bitrate"]) {
    if (!fd)
      r.fail(node["data_bitrate"], field + ".data_bitrate", "only a canfd bus has a data bitrate");
    b.data_bitrate = r.positive(node["data_bitrate"], field + ".data_bitrate");
    if (b.data_bitrate < b.bitrate)
      r.fail(node["data_bitrate"], field + ".data_bitrate",
             "below the nominal bitrate, got '" + node["data_bitrate"].Scalar() + "'");
  } else {
    b.data_bitrate = fd ? 5'000'000.0 : b.bitrate;
  }
  if (!fd) b.data_bitrate = b.bitrate;
  b.pack_commands = fd;
  if (node["pack_commands"]) {
    b.pack_commands = r.boolean(node["pack_commands"], field + ".pack_commands");
    if (b.pack_commands && !fd)
      r.fail(node["pack_commands"], field + ".pack_commands",
             "command packing needs a canfd bus");
  }
  if (node["packed_cob_id"])
    b.packed_cob_id = static_cast<std::uint32_t>(
        r.integer(node["packed_cob_id"], field + ".packed_cob_id", 1, 0x7FF));
}

// The COB-IDs a drive on `node` uses (packed command frames must not collide with them).
bool uses_cob_id(std::uint8_t node, std::uint32_t id) {
  namespace co = can::canopen;
  return id == co::kEmcyBase + node || id == co::kTpdo1Base + node ||
         id == co::kRpdo1Base + node || id == co::kTpdo2Base + node ||
         id == co::kSdoTxBase + node || id == co::kSdoRxBase + node ||
         id == co::kHeartbeatBase + node;
}

// node[key], or an undefined node when `node` is not a map (yaml-cpp throws on chained
// access through missing keys).
YAML::Node child(const YAML::Node& node, const char* key) {
  if (!node.IsDefined() || !node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return node[key];
}

// The loop rate (agreeing with parameters.control_period), the bus load limit, the bit
// stuffing assumed and the timeouts.
void read_timing(const Reader& r, const YAML::Node& root, const YAML::Node& drives, DrivesConfig& c) {
  const YAML::Node period = child(child(root, "parameters"), "control_period");
  if (drives["loop_rate"]) {
    c.loop_rate = r.positive(drives["loop_rate"], "drives.loop_rate");
    if (period.IsDefined() && period.IsScalar()) {
      const double p = r.positive(period, "parameters.control_period");
      if (std::abs(c.loop_rate * p - 1.0) > 1e-9)
        r.fail(drives["loop_rate"], "drives.loop_rate",
               "disagrees with parameters.control_period " + period.Scalar() + " s, got '" +
                   drives["loop_rate"].Scalar() + "'");
    }
  } else if (period.IsDefined() && period.IsScalar()) {
    c.loop_rate = 1.0 / r.positive(period, "parameters.control_period");
  }
  if (c.loop_rate > 100'000.0)
    r.fail(drives["loop_rate"], "drives.loop_rate", "above 100 kHz");
  if (drives["load_limit"]) {
    c.load_limit = r.positive(drives["load_limit"], "drives.load_limit");
    if (c.load_limit > 1.0)
      r.fail(drives["load_limit"], "drives.load_limit",
             "a fraction of the cycle in (0, 1], got '" + drives["load_limit"].Scalar() + "'");
  }
  if (drives["bit_stuffing"]) {
    const std::string s = r.text(drives["bit_stuffing"], "drives.bit_stuffing");
    if (s == "worst_case") c.bit_stuffing = BitStuffing::worst_case;
    else if (s == "none") c.bit_stuffing = BitStuffing::none;
    else r.fail(drives["bit_stuffing"], "drives.bit_stuffing",
                "expected 'worst_case' or 'none', got '" + s + "'");
  }
  if (drives["heartbeat_period"])
    c.heartbeat_period = r.positive(drives["heartbeat_period"], "drives.heartbeat_period");
  if (drives["heartbeat_timeout"])
    c.heartbeat_timeout = r.positive(drives["heartbeat_timeout"], "drives.heartbeat_timeout");
  else
    c.heartbeat_timeout = 3.0 * c.heartbeat_period;
  if (c.heartbeat_timeout <= c.heartbeat_period)
    r.fail(drives["heartbeat_timeout"], "drives.heartbeat_timeout",
           "must be longer than heartbeat_period");
  if (drives["feedback_timeout_cycles"])
    c.feedback_timeout_cycles = static_cast<std::uint32_t>(
        r.integer(drives["feedback_timeout_cycles"], "drives.feedback_timeout_cycles", 1, 1000000));
}

// drives.buses: each bus once, each interface once.
YAML::Node read_buses(const Reader& r, const YAML::Node& drives, DrivesConfig& c) {
  const YAML::Node buses = r.required(drives, "drives", "buses");
  if (!buses.IsSequence() || buses.size() == 0)
    r.fail(buses, "drives.buses", "expected a non-empty list of buses");
  if (buses.size() > 255) r.fail(buses, "drives.buses", "more than 255 buses");
  for (std::size_t i = 0; i < buses.size(); ++i) {
    BusConfig b;
    read_bus(r, buses[i], "drives.buses[" + std::to_string(i) + "]", b);
    for (const auto& other : c.buses) {
      if (other.name == b.name)
        r.fail(buses[i]["name"], "drives.buses[" + std::to_string(i) + "].name",
               "bus name used twice: '" + b.name + "'");
      if (other.interface == b.interface)
        r.fail(buses[i]["interface"], "drives.buses[" + std::to_string(i) + "].interface",
               "interface used by two buses: '" + b.interface + "'");
    }
    c.buses.push_back(b);
  }
  return buses;
}

// One entry of drives.joints: its bus, node and scaling, against the joints read before it.
JointDriveConfig read_joint(const Reader& r, const YAML::Node& key, const YAML::Node& n, const DrivesConfig& c) {
  JointDriveConfig j;
  j.name = r.text(key, "drives.joints");
  const std::string field = "drives.joints." + j.name;
  r.only_keys(n, field,
              {"bus", "node", "counts_per_revolution", "gear_ratio", "rated_torque", "sign",
               "offset"});
  j.line = r.line(key);
  const YAML::Node bus = r.required(n, field, "bus");
  const std::string bus_name = r.text(bus, field + ".bus");
  bool found = false;
  for (std::size_t b = 0; b < c.buses.size(); ++b)
    if (c.buses[b].name == bus_name) {
      j.bus = b;
      found = true;
    }
  if (!found) r.fail(bus, field + ".bus", "no bus named '" + bus_name + "'");
  const YAML::Node node = r.required(n, field, "node");
  j.node = static_cast<std::uint8_t>(r.integer(node, field + ".node", 1, 127));
  j.scaling.counts_per_revolution =
      r.positive(r.required(n, field, "counts_per_revolution"), field + ".counts_per_revolution");
  j.scaling.gear_ratio = r.positive(r.required(n, field, "gear_ratio"), field + ".gear_ratio");
  j.scaling.rated_torque =
      r.positive(r.required(n, field, "rated_torque"), field + ".rated_torque");
  if (n["sign"]) {
    j.scaling.sign = r.number(n["sign"], field + ".sign");
    if (j.scaling.sign != 1.0 && j.scaling.sign != -1.0)
      r.fail(n["sign"], field + ".sign", "expected 1 or -1, got '" + n["sign"].Scalar() + "'");
  }
  if (n["offset"]) j.scaling.offset = r.number(n["offset"], field + ".offset");
  for (const auto& other : c.joints) {
    if (other.name == j.name) r.fail(key, field, "joint listed twice");
    if (other.bus == j.bus && other.node == j.node)
      r.fail(node, field + ".node",
             "node " + std::to_string(j.node) + " is already " + other.name + "'s on bus '" +
                 bus_name + "'");
  }
  return j;
}

// drives.joints: a map from each joint's name to its drive.
void read_joints(const Reader& r, const YAML::Node& drives, DrivesConfig& c) {
  const YAML::Node joints = r.required(drives, "drives", "joints");
  if (!joints.IsMap() || joints.size() == 0)
    r.fail(joints, "drives.joints", "expected a map from joint name to its drive");
  for (const auto& kv : joints) c.joints.push_back(read_joint(r, kv.first, kv.second, c));
}

// A bus that packs its commands into one frame: its COB-ID free and its drives fitting it.
void check_packing(const Reader& r, const YAML::Node& buses, const DrivesConfig& c) {
  for (std::size_t b = 0; b < c.buses.size(); ++b) {
    const BusConfig& bus = c.buses[b];
    std::size_t count = 0;
    for (const auto& j : c.joints) {
      if (j.bus != b) continue;
      ++count;
      if (bus.pack_commands && uses_cob_id(j.node, bus.packed_cob_id))
        r.fail(buses[b]["packed_cob_id"] ? buses[b]["packed_cob_id"] : buses[b], "drives.buses[" + std::to_string(b) + "].packed_cob_id",
               "collides with a COB-ID of node " + std::to_string(j.node) + " (" + j.name + ")");
    }
    if (bus.pack_commands && bus.packed_cob_id == can::canopen::kSyncCobId)
      r.fail(buses[b], "drives.buses[" + std::to_string(b) + "].packed_cob_id", "is the SYNC COB-ID");
    if (bus.pack_commands && count > can::pdo::kMaxPackedDrives)
      r.fail(buses[b], "drives.buses[" + std::to_string(b) + "]",
             std::to_string(count) + " drives do not fit one packed command frame (at most " +
                 std::to_string(can::pdo::kMaxPackedDrives) + ")");
  }
}

// Against the robot's driven joints, when the file has them: each has a drive, each drive
// is a driven joint, and the drives take the driven joints' order.
void order_as_driven(const Reader& r, const YAML::Node& root, DrivesConfig& c) {
  const YAML::Node joints = child(child(root, "drives"), "joints");
  const YAML::Node driven = child(child(child(root, "agents"), "robot"), "driven_joints");
  if (driven.IsDefined() && driven.IsSequence()) {
    std::vector<JointDriveConfig> ordered;
    for (std::size_t i = 0; i < driven.size(); ++i) {
      const std::string name = r.text(driven[i], "agents.robot.driven_joints[" + std::to_string(i) + "]");
      bool found = false;
      for (const auto& j : c.joints)
        if (j.name == name) {
          ordered.push_back(j);
          found = true;
        }
      if (!found) r.fail(joints, "drives.joints", "driven joint '" + name + "' has no drive");
    }
    for (const auto& j : c.joints) {
      bool driven_joint = false;
      for (const auto& o : ordered) driven_joint = driven_joint || o.name == j.name;
      if (!driven_joint)
        r.fail(joints[j.name], "drives.joints." + j.name,
               "not a driven joint of agents.robot");
    }
    c.joints = std::move(ordered);
  }
}

DrivesConfig read(const YAML::Node& root, const std::string& path) {
  const Reader r(path);
  if (!root.IsMap()) r.fail(root, "(top level)", "expected a map");
  const YAML::Node drives = root["drives"];
  if (!drives.IsDefined() || drives.IsNull()) r.fail(root, "(top level)", "no 'drives' section");
  r.only_keys(drives, "drives",
              {"loop_rate", "load_limit", "bit_stuffing", "heartbeat_period", "heartbeat_timeout",
               "feedback_timeout_cycles", "buses", "joints"});
  DrivesConfig c;
  c.path = path;
  c.line = r.line(drives);

  read_timing(r, root, drives, c);
  const YAML::Node buses = read_buses(r, drives, c);
  read_joints(r, drives, c);
  check_packing(r, buses, c);
  order_as_driven(r, root, c);
  return c;
}

}  // namespace

DrivesConfigResult parse_drives_config(const std::string& yaml_text, const std::string& path) {
  DrivesConfigResult result;
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    result.config = read(root, path);
    result.ok = true;
  } catch (const Failure& f) {
    result.error = f.message;
  } catch (const YAML::Exception& e) {
    result.error = path + ":" + std::to_string(e.mark.line + 1) + ": YAML: " + printable(e.msg);
  }
  return result;
}

DrivesConfigResult load_drives_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    DrivesConfigResult result;
    result.error = path + ": cannot open the file for reading";
    return result;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_drives_config(text.str(), path);
}

bool order_drives(const DrivesConfig& config, const std::vector<std::string>& joints,
                  DrivesConfig& ordered, std::string& error) {
  ordered = config;
  ordered.joints.clear();
  for (const auto& name : joints) {
    const JointDriveConfig* found = nullptr;
    for (const auto& j : config.joints)
      if (j.name == name) found = &j;
    if (found == nullptr) {
      error = config.path + ": drives.joints: no drive for the robot joint '" + name + "'";
      return false;
    }
    ordered.joints.push_back(*found);
  }
  return true;
}

}  // namespace ergolift::platform
