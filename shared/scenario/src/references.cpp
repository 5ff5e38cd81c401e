#include "ergolift/scenario/references.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>

#include "ergolift/input_error.hpp"
#include "ergolift/yaml/field_reader.hpp"

namespace ergolift::scenario {
namespace {

using Reader = yaml::FieldReader<InputError>;

Eigen::Vector3d vector3(const Reader& r, const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 3) r.fail(node, field, "expected [x, y, z]");
  return {r.number(node[0], field + "[0]"), r.number(node[1], field + "[1]"), r.number(node[2], field + "[2]")};
}

// {position: [x, y, z], orientation: [w, x, y, z]}, the quaternion of unit norm (to 1e-6).
void read_pose(const Reader& r, const YAML::Node& node, const std::string& field, Eigen::Vector3d& p,
               Eigen::Matrix3d& R) {
  r.only_keys(node, field, {"position", "orientation"});
  p = vector3(r, r.required(node, field, "position"), field + ".position");
  const YAML::Node q = r.required(node, field, "orientation");
  if (!q.IsSequence() || q.size() != 4) r.fail(q, field + ".orientation", "expected [w, x, y, z]");
  const Eigen::Quaterniond quat(r.number(q[0], field + ".orientation[0]"), r.number(q[1], field + ".orientation[1]"),
                                r.number(q[2], field + ".orientation[2]"), r.number(q[3], field + ".orientation[3]"));
  if (std::abs(quat.norm() - 1.0) > 1e-6)
    r.fail(q, field + ".orientation", "not a unit quaternion (norm " + std::to_string(quat.norm()) + ")");
  R = quat.normalized().toRotationMatrix();
}

AgentReference read_agent(const Reader& r, const YAML::Node& posture, const std::string& field, const char* key,
                          const std::vector<std::string_view>& names, bool pose) {
  const std::string f = field + "." + key;
  const YAML::Node node = r.required(posture, field, key);
  if (!node.IsMap()) r.fail(node, f, "expected a map");
  AgentReference a;
  if (pose) read_pose(r, r.required(node, f, "base"), f + ".base", a.p_IB, a.R_IB);
  const YAML::Node joints = r.required(node, f, "joints");
  if (!joints.IsMap()) r.fail(joints, f + ".joints", "expected a map");
  a.joints.resize(static_cast<Eigen::Index>(names.size()));
  for (std::size_t j = 0; j < names.size(); ++j) {
    const std::string name(names[j]);
    const YAML::Node v = joints[name];
    if (!v) r.fail(joints, f + ".joints", "missing joint '" + name + "'");
    a.joints(static_cast<Eigen::Index>(j)) = r.number(v, f + ".joints." + name);
  }
  return a;
}

void check_rising_evenly(const Reader& r, const YAML::Node& p, const std::string& field,
                         const std::vector<ReferencePosture>& before, double height) {
  if (before.empty()) return;
  const double step = height - before.back().height;
  const double first = before.size() >= 2 ? before[1].height - before[0].height : step;
  if (!(step > 0.0)) r.fail(p["height"], field + ".height", "the heights must rise, got " + std::to_string(height));
  if (std::abs(step - first) > 1e-6 * std::max(1.0, std::abs(first)))
    r.fail(p["height"], field + ".height",
           "the heights must rise evenly (ergolift plan --heights FROM:TO:N), got " + std::to_string(height));
}

ReferencePosture read_posture(const Reader& r, const YAML::Node& p, const std::string& field,
                              const ReferencesRequest& request) {
  if (!p.IsMap()) r.fail(p, field, "expected a map");
  ReferencePosture posture;
  if (request.poses) {
    posture.height = r.number(r.required(p, field, "height"), field + ".height");
    read_pose(r, r.required(p, field, "box"), field + ".box", posture.p_box, posture.R_box);
  } else if (p["height"]) {
    posture.height = r.number(p["height"], field + ".height");
  }
  posture.robot = read_agent(r, p, field, "robot", request.robot_joints, request.poses);
  if (!request.human_joints.empty())
    posture.human = read_agent(r, p, field, "human", request.human_joints, request.poses);
  return posture;
}

}  // namespace

References read_references(const std::string& path, const ReferencesRequest& request) {
  const Reader r(path);
  const YAML::Node root = r.load("references file");
  if (!root.IsMap()) r.fail(root, "(top level)", "expected a map");
  if (const YAML::Node format = root["format"]; format && r.text(format, "format") != kReferencesFormat)
    r.fail(format, "format", "expected '" + std::string(kReferencesFormat) + "', got '" + format.Scalar() + "'");
  const YAML::Node postures = root["postures"];
  if (!postures || !postures.IsSequence() || postures.size() < std::max<std::size_t>(1, request.min_postures))
    r.fail(root, "postures",
           request.min_postures > 1 ? "a list of at least " + std::to_string(request.min_postures) + " postures needed"
                                    : std::string("missing or empty list"));
  References out;
  if (const YAML::Node s = root["scenario"]) {
    out.scenario = r.text(s, "scenario");
    if (!request.scenario.empty() && out.scenario != request.scenario)
      r.fail(s, "scenario", "planned for scenario '" + out.scenario + "', these kernels are of '" +
                                std::string(request.scenario) + "'");
  }
  if (const YAML::Node s = root["scenario_file"]) out.scenario_file = r.text(s, "scenario_file");
  out.poses = request.poses;
  out.robot_joints.assign(request.robot_joints.begin(), request.robot_joints.end());
  out.human_joints.assign(request.human_joints.begin(), request.human_joints.end());
  for (std::size_t i = 0; i < postures.size(); ++i) {
    const std::string field = "postures[" + std::to_string(i) + "]";
    ReferencePosture posture = read_posture(r, postures[i], field, request);
    if (request.even_heights) check_rising_evenly(r, postures[i], field, out.postures, posture.height);
    out.postures.push_back(std::move(posture));
  }
  return out;
}

std::vector<Eigen::VectorXd> read_robot_postures(const std::string& path,
                                                 const std::vector<std::string_view>& robot_joints,
                                                 std::string_view scenario) {
  ReferencesRequest request;
  request.robot_joints = robot_joints;
  request.scenario = scenario;
  std::vector<Eigen::VectorXd> out;
  for (ReferencePosture& p : read_references(path, request).postures) out.push_back(std::move(p.robot.joints));
  return out;
}

}  // namespace ergolift::scenario
