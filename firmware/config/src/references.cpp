#include "ergolift/config/references.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "ergolift/codegen/scenario.hpp"

namespace ergolift::config {
namespace {

[[noreturn]] void fail(const std::string& path, const YAML::Node& node, const std::string& field,
                       const std::string& what) {
  std::ostringstream out;
  out << path;
  if (node.IsDefined() && node.Mark().line >= 0) out << ":" << node.Mark().line + 1;
  out << ": " << field << ": " << what;
  throw codegen::InputError(out.str());
}

double number(const std::string& path, const YAML::Node& node, const std::string& field) {
  double v = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || !std::isfinite(v))
    fail(path, node, field, "not a finite number");
  return v;
}

}  // namespace

std::vector<ReferencePosture> read_references(const std::string& path,
                                              const std::vector<std::string_view>& robot_joints) {
  if (!std::filesystem::is_regular_file(path))
    throw codegen::InputError(path + ": cannot open the references file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    std::ostringstream out;
    out << path << ":" << e.mark.line + 1 << ": malformed YAML: " << e.msg;
    throw codegen::InputError(out.str());
  }
  if (!root.IsMap()) fail(path, root, "(top level)", "expected a map");
  const YAML::Node postures = root["postures"];
  if (!postures || !postures.IsSequence() || postures.size() == 0)
    fail(path, root, "postures", "missing or empty list");
  std::vector<ReferencePosture> out;
  for (std::size_t i = 0; i < postures.size(); ++i) {
    const std::string field = "postures[" + std::to_string(i) + "]";
    const YAML::Node p = postures[i];
    ReferencePosture posture;
    if (p["height"]) posture.height = number(path, p["height"], field + ".height");
    const YAML::Node joints = p["robot"]["joints"];
    if (!joints || !joints.IsMap()) fail(path, p, field + ".robot.joints", "missing map");
    posture.robot_joints.resize(static_cast<Eigen::Index>(robot_joints.size()));
    for (std::size_t j = 0; j < robot_joints.size(); ++j) {
      const std::string name(robot_joints[j]);
      const YAML::Node v = joints[name];
      if (!v) fail(path, joints, field + ".robot.joints", "missing joint '" + name + "'");
      posture.robot_joints(static_cast<Eigen::Index>(j)) =
          number(path, v, field + ".robot.joints." + name);
    }
    out.push_back(std::move(posture));
  }
  return out;
}

}  // namespace ergolift::config
