#include "ergolift/scenario/references.hpp"

#include <yaml-cpp/yaml.h>

#include "ergolift/input_error.hpp"
#include "ergolift/yaml/field_reader.hpp"

namespace ergolift::scenario {
namespace {

using Reader = yaml::FieldReader<InputError>;

}  // namespace

std::vector<ReferencePosture> read_references(const std::string& path,
                                              const std::vector<std::string_view>& robot_joints) {
  const Reader r(path);
  const YAML::Node root = r.load("references file");
  if (!root.IsMap()) r.fail(root, "(top level)", "expected a map");
  const YAML::Node postures = root["postures"];
  if (!postures || !postures.IsSequence() || postures.size() == 0)
    r.fail(root, "postures", "missing or empty list");
  std::vector<ReferencePosture> out;
  for (std::size_t i = 0; i < postures.size(); ++i) {
    const std::string field = "postures[" + std::to_string(i) + "]";
    const YAML::Node p = postures[i];
    ReferencePosture posture;
    if (!p.IsMap()) r.fail(p, field, "expected a map");
    if (p["height"]) posture.height = r.number(p["height"], field + ".height");
    const YAML::Node robot = p["robot"];
    const YAML::Node joints = robot && robot.IsMap() ? robot["joints"] : YAML::Node();
    if (!joints || !joints.IsMap()) r.fail(p, field + ".robot.joints", "missing map");
    posture.robot_joints.resize(static_cast<Eigen::Index>(robot_joints.size()));
    for (std::size_t j = 0; j < robot_joints.size(); ++j) {
      const std::string name(robot_joints[j]);
      const YAML::Node v = joints[name];
      if (!v) r.fail(joints, field + ".robot.joints", "missing joint '" + name + "'");
      posture.robot_joints(static_cast<Eigen::Index>(j)) =
          r.number(v, field + ".robot.joints." + name);
    }
    out.push_back(std::move(posture));
  }
  return out;
}

}  // namespace ergolift::scenario
