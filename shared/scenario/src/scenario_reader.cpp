#include "ergolift/scenario/scenario.hpp"

#include "ergolift/yaml/field_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <system_error>

namespace ergolift::scenario {
namespace {

constexpr double kMaxGravity = 100.0;  // m/s^2, ten times Earth's


namespace fs = std::filesystem;

// The scenario's field types on top of the shared one-line errors.
class Reader : public yaml::FieldReader<InputError> {
 public:
  using FieldReader::FieldReader;

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& field) const {
    const std::vector<double> v = numbers(node, field);
    if (v.size() != 3) fail(node, field, "expected 3 numbers, got " + std::to_string(v.size()));
    return {v[0], v[1], v[2]};
  }

  std::array<double, 2> interval(const YAML::Node& node, const std::string& field) const {
    const std::vector<double> v = numbers(node, field);
    if (v.size() != 2) fail(node, field, "expected [min, max]");
    if (!(v[0] < v[1]))
      fail(node, field, "min must be below max ([" + std::to_string(v[0]) + ", " +
                            std::to_string(v[1]) + "])");
    return {v[0], v[1]};
  }

  std::vector<std::string> strings(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence()) fail(node, field, "expected a list of names");
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item = field + "[" + std::to_string(i) + "]";
      std::string name = text(node[i], item);
      if (!seen.insert(name).second) fail(node[i], item, "duplicate name '" + name + "'");
      out.push_back(std::move(name));
    }
    return out;
  }

};

AgentSpec read_agent(const Reader& r, const YAML::Node& node, const std::string& name,
                     const fs::path& folder) {
  const std::string field = "agents." + name;
  r.only_keys(node, field,
              {"urdf", "base", "floating_base", "driven_joints", "held_joints", "frames",
               "mass"});
  AgentSpec agent;
  agent.name = name;
  const YAML::Node urdf = r.required(node, field, "urdf");
  const fs::path urdf_path = r.text(urdf, field + ".urdf");
  agent.urdf = (urdf_path.is_absolute() ? urdf_path : folder / urdf_path).lexically_normal();
  std::error_code error;  // a name too long for the file system throws without one
  if (!fs::is_regular_file(agent.urdf, error))
    r.fail(urdf, field + ".urdf",
           (error ? error.message() + ": '" + agent.urdf + "'" : "no such file '" + agent.urdf + "'"));
  agent.base = r.text(r.required(node, field, "base"), field + ".base");
  if (node["floating_base"])
    agent.floating_base = r.boolean(node["floating_base"], field + ".floating_base");
  if (node["driven_joints"])
    agent.driven_joints = r.strings(node["driven_joints"], field + ".driven_joints");
  if (const YAML::Node held = node["held_joints"]) {
    if (!held.IsMap()) r.fail(held, field + ".held_joints", "expected a map joint: value");
    for (const auto& kv : held) {
      const std::string joint = r.key(kv.first, field + ".held_joints");
      const double value = r.number(kv.second, field + ".held_joints." + joint);
      for (const auto& d : agent.driven_joints)
        if (d == joint)
          r.fail(kv.first, field + ".held_joints",
                 "joint '" + joint + "' is both driven and held");
      agent.held_joints.emplace_back(joint, value);
    }
  }
  if (const YAML::Node frames = node["frames"]) {
    if (!frames.IsSequence()) r.fail(frames, field + ".frames", "expected a list");
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::string f = field + ".frames[" + std::to_string(i) + "]";
      r.only_keys(frames[i], f, {"name", "link", "xyz", "rpy"});
      ExtraFrame frame;
      frame.name = r.text(r.required(frames[i], f, "name"), f + ".name");
      frame.link = r.text(r.required(frames[i], f, "link"), f + ".link");
      if (frames[i]["xyz"]) frame.xyz = r.vector3(frames[i]["xyz"], f + ".xyz");
      if (frames[i]["rpy"]) frame.rpy = r.vector3(frames[i]["rpy"], f + ".rpy");
      agent.frames.push_back(frame);
    }
  }
  if (node["mass"]) {
    const double mass = r.number(node["mass"], field + ".mass");
    if (!(mass > 0.0)) r.fail(node["mass"], field + ".mass", "must be positive");
    agent.mass = mass;
  }
  return agent;
}

Contact read_contact(const Reader& r, const YAML::Node& node, const std::string& field,
                     const Scenario& scenario) {
  r.only_keys(node, field,
              {"name", "type", "agent", "frame", "object", "friction", "torsional_friction",
               "min_normal_force", "sole", "normal", "hold"});
  Contact c;
  c.name = r.text(r.required(node, field, "name"), field + ".name");
  const YAML::Node type = r.required(node, field, "type");
  const std::string kind = r.text(type, field + ".type");
  if (kind == "foot") {
    c.kind = ContactKind::foot;
  } else if (kind == "grasp") {
    c.kind = ContactKind::grasp;
    c.min_normal_force = defaults::grasp_min_normal_force;
  } else {
    r.fail(type, field + ".type", "expected foot or grasp, got '" + kind + "'");
  }
  const YAML::Node agent = r.required(node, field, "agent");
  c.agent = r.text(agent, field + ".agent");
  if (!scenario.find_agent(c.agent))
    r.fail(agent, field + ".agent", "no agent named '" + c.agent + "'");
  if (c.agent == "object") r.fail(agent, field + ".agent", "the robot or the human touches");
  c.frame = r.text(r.required(node, field, "frame"), field + ".frame");
  if (c.kind == ContactKind::grasp) {
    const YAML::Node object = r.required(node, field, "object");
    r.only_keys(object, field + ".object", {"agent", "frame"});
    const YAML::Node other = r.required(object, field + ".object", "agent");
    c.other_agent = r.text(other, field + ".object.agent");
    if (!scenario.find_agent(c.other_agent))
      r.fail(other, field + ".object.agent", "no agent named '" + c.other_agent + "'");
    if (c.other_agent != "object")
      r.fail(other, field + ".object.agent",
             "a grasp holds the object ('" + c.other_agent + "')");
    c.other_frame =
        r.text(r.required(object, field + ".object", "frame"), field + ".object.frame");
    if (const YAML::Node hold = node["hold"]) {
      const std::string h = r.text(hold, field + ".hold");
      if (h == "point")
        c.point_hold = true;
      else if (h != "rigid")
        r.fail(hold, field + ".hold", "expected rigid or point, got '" + h + "'");
    }
  } else if (node["object"]) {
    r.fail(node["object"], field + ".object", "a foot contact touches the ground");
  } else if (node["hold"]) {
    r.fail(node["hold"], field + ".hold", "only a grasp has a hold");
  }
  auto positive = [&](const char* key, double& value, bool allow_zero) {
    if (!node[key]) return;
    value = r.number(node[key], field + "." + key);
    if (value < 0.0 || (!allow_zero && value == 0.0))
      r.fail(node[key], field + "." + key,
             std::string("must be ") + (allow_zero ? "non-negative" : "positive") + " (" +
                 node[key].Scalar() + ")");
  };
  positive("friction", c.friction, false);
  positive("torsional_friction", c.torsional_friction, true);
  positive("min_normal_force", c.min_normal_force, true);
  if (const YAML::Node sole = node["sole"]) {
    r.only_keys(sole, field + ".sole", {"x", "y"});
    c.sole_x = r.interval(r.required(sole, field + ".sole", "x"), field + ".sole.x");
    c.sole_y = r.interval(r.required(sole, field + ".sole", "y"), field + ".sole.y");
  }
  if (node["normal"]) {
    const Eigen::Vector3d normal = r.vector3(node["normal"], field + ".normal");
    if (normal.norm() < 1e-9) r.fail(node["normal"], field + ".normal", "zero vector");
    Eigen::Map<Eigen::Vector3d>(c.normal.data()) = normal.normalized();
  }
  return c;
}

}  // namespace

const AgentSpec* Scenario::find_agent(const std::string& agent_name) const {
  for (const auto& a : agents)
    if (a.name == agent_name) return &a;
  return nullptr;
}

double Scenario::parameter(const std::string& key) const {
  const auto it = parameters.find(key);
  if (it == parameters.end() || it->second.size() != 1)
    throw InputError(path + ": parameters." + key + ": not a scalar parameter");
  return it->second.front();
}

Scenario load_scenario(const std::string& path) {
  const Reader r(path);
  const YAML::Node root = r.load("scenario file");
  if (!root.IsMap()) r.fail(root, "(top level)", "expected a map");
  // `drives` (the CAN bus plan and per-joint drive scaling) belongs to the robot computer
  // and is read by firmware/platform; the generator only lets it through.
  r.only_keys(root, "(top level)",
              {"name", "gravity", "agents", "contacts", "parameters", "drives"});

  Scenario s;
  s.path = path;
  s.name = root["name"] ? r.text(root["name"], "name") : fs::path(path).stem().string();
  for (char ch : s.name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'))
      r.fail(root["name"], "name", "must be a C++ identifier ('" + s.name + "')");
  if (root["gravity"]) {
    s.gravity = r.vector3(root["gravity"], "gravity");
    // Finite numbers can still be no gravity a body meets: -1e300 passes every parse and
    // turns every torque, and the planner's postures, into inf and NaN.
    if (!(s.gravity.norm() <= kMaxGravity))
      r.fail(root["gravity"], "gravity",
             "magnitude " + std::to_string(s.gravity.norm()) + " m/s^2 is beyond " +
                 std::to_string(static_cast<int>(kMaxGravity)) + " (Earth's is 9.81)");
  }

  const YAML::Node agents = r.required(root, "(top level)", "agents");
  r.only_keys(agents, "agents", {"robot", "human", "object"});
  const fs::path folder = fs::path(path).parent_path();
  for (const char* name : {"robot", "human", "object"})
    if (agents[name]) s.agents.push_back(read_agent(r, agents[name], name, folder));
  if (s.agents.empty()) r.fail(agents, "agents", "no agent");

  if (const YAML::Node contacts = root["contacts"]) {
    if (!contacts.IsSequence()) r.fail(contacts, "contacts", "expected a list");
    std::set<std::string> names;
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const std::string field = "contacts[" + std::to_string(i) + "]";
      Contact c = read_contact(r, contacts[i], field, s);
      if (!names.insert(c.name).second)
        r.fail(contacts[i], field + ".name", "duplicate contact '" + c.name + "'");
      s.contacts.push_back(std::move(c));
    }
  }

  s.parameters = default_parameters();
  if (const YAML::Node params = root["parameters"])
    read_parameters(params, path, "parameters", s.parameters);
  return s;
}

}  // namespace ergolift::scenario
