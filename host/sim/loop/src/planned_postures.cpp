#include "ergolift/sim/planned_postures.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <Eigen/Geometry>

#include "ergolift/scenario/scenario.hpp"
#include "ergolift/yaml/field_reader.hpp"

namespace ergolift::sim {
namespace {

using Reader = yaml::FieldReader<ergolift::InputError>;

Eigen::Vector3d vector3(const Reader& r, const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence() || node.size() != 3) r.fail(node, field, "expected [x, y, z]");
  return {r.number(node[0], field + "[0]"), r.number(node[1], field + "[1]"), r.number(node[2], field + "[2]")};
}

// {position: [x, y, z], orientation: [w, x, y, z]}, the quaternion of unit norm (to 1e-6).
void pose(const Reader& r, const YAML::Node& node, const std::string& field, Eigen::Vector3d& p,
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

PlannedAgent agent(const Reader& r, const YAML::Node& posture, const std::string& field, const char* key,
                   const std::vector<std::string_view>& names) {
  const std::string f = field + "." + key;
  const YAML::Node node = r.required(posture, field, key);
  if (!node.IsMap()) r.fail(node, f, "expected a map");
  PlannedAgent a;
  pose(r, r.required(node, f, "base"), f + ".base", a.p_IB, a.R_IB);
  const YAML::Node joints = r.required(node, f, "joints");
  if (!joints.IsMap()) r.fail(joints, f + ".joints", "expected a map");
  a.s.resize(static_cast<Eigen::Index>(names.size()));
  for (std::size_t j = 0; j < names.size(); ++j) {
    const std::string name(names[j]);
    const YAML::Node v = joints[name];
    if (!v) r.fail(joints, f + ".joints", "missing joint '" + name + "'");
    a.s(static_cast<Eigen::Index>(j)) = r.number(v, f + ".joints." + name);
  }
  return a;
}

}  // namespace

std::vector<PlannedPosture> read_planned_postures(const std::string& path,
                                                  const std::vector<std::string_view>& robot_joints,
                                                  const std::vector<std::string_view>& human_joints) {
  const Reader r(path);
  const YAML::Node root = r.load("references file");
  if (!root.IsMap()) r.fail(root, "(top level)", "expected a map");
  const YAML::Node postures = root["postures"];
  if (!postures || !postures.IsSequence() || postures.size() < 2)
    r.fail(root, "postures", "a lift needs a list of at least two postures");
  std::vector<PlannedPosture> out;
  for (std::size_t i = 0; i < postures.size(); ++i) {
    const std::string field = "postures[" + std::to_string(i) + "]";
    const YAML::Node p = postures[i];
    if (!p.IsMap()) r.fail(p, field, "expected a map");
    PlannedPosture posture;
    posture.height = r.number(r.required(p, field, "height"), field + ".height");
    pose(r, r.required(p, field, "box"), field + ".box", posture.p_box, posture.R_box);
    posture.robot = agent(r, p, field, "robot", robot_joints);
    posture.human = agent(r, p, field, "human", human_joints);
    if (i >= 1) {
      const double step = posture.height - out.back().height;
      const double first = i >= 2 ? out[1].height - out[0].height : step;
      if (!(step > 0.0)) r.fail(p["height"], field + ".height", "the heights must rise, got " + std::to_string(posture.height));
      if (std::abs(step - first) > 1e-6 * std::max(1.0, std::abs(first)))
        r.fail(p["height"], field + ".height",
               "the heights must rise evenly (ergolift plan --heights FROM:TO:N), got " + std::to_string(posture.height));
    }
    out.push_back(std::move(posture));
  }
  return out;
}

}  // namespace ergolift::sim
