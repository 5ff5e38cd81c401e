#include <cstdio>
#include <Eigen/Geometry>

#include "ergolift/input_error.hpp"
#include "ergolift/scenario/atomic_file.hpp"
#include "ergolift/scenario/references.hpp"

namespace ergolift::scenario {
namespace {

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string vec3(const Eigen::Vector3d& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

std::string pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return "{position: " + vec3(p) + ", orientation: [" + num(q.w()) + ", " + num(q.x()) + ", " + num(q.y()) +
         ", " + num(q.z()) + "]}";
}

void named(std::string& o, const char* indent, const std::vector<std::string>& names, const Eigen::VectorXd& v) {
  for (std::size_t j = 0; j < names.size(); ++j)
    o += indent + names[j] + ": " + num(v(static_cast<Eigen::Index>(j))) + "\n";
}

void agent(std::string& o, const char* key, const References& refs, const std::vector<std::string>& names,
           const AgentReference& a) {
  o += std::string("    ") + key + ":\n";
  if (refs.poses) o += "      base: " + pose(a.p_IB, a.R_IB) + "\n";
  o += "      joints:\n";
  named(o, "        ", names, a.joints);
  if (a.torques.size() > 0) {
    o += "      torques:\n";
    named(o, "        ", names, a.torques);
  }
}

}  // namespace

std::string format_references(const References& refs) {
  std::string o =
      "# Reference postures (ergolift references file; format: host/planner/README.md).\n"
      "# SI units, radians; poses in the inertial frame, orientations as quaternions [w, x, y, z].\n";
  o += "format: " + std::string(kReferencesFormat) + "\n";
  if (!refs.scenario.empty()) o += "scenario: " + refs.scenario + "\n";
  if (!refs.scenario_file.empty()) o += "scenario_file: \"" + refs.scenario_file + "\"\n";
  if (refs.torque_weights)
    o += "torque_weights: {robot: " + num((*refs.torque_weights)[0]) + ", human: " + num((*refs.torque_weights)[1]) +
         "}\n";
  o += "postures:\n";
  for (const ReferencePosture& p : refs.postures) {
    // The posture's keys at the list item's indentation; the first one then follows the dash.
    std::string item;
    if (refs.poses) item += "    height: " + num(p.height) + "\n";
    if (p.cost) item += "    cost: " + num(*p.cost) + "\n";
    if (p.residual) item += "    residual: " + num(*p.residual) + "\n";
    if (refs.poses) item += "    box: " + pose(p.p_box, p.R_box) + "\n";
    agent(item, "robot", refs, refs.robot_joints, p.robot);
    if (!refs.human_joints.empty()) agent(item, "human", refs, refs.human_joints, p.human);
    if (!p.contacts.empty()) {
      item += "    contacts:\n";
      for (const ContactReference& c : p.contacts)
        item += "      " + c.name + ": {frame: " + pose(c.p_IC, c.R_IC) + ", force: " + vec3(c.wrench.head<3>()) +
                ", torque: " + vec3(c.wrench.tail<3>()) + "}\n";
    }
    o += "  - " + item.substr(4);
  }
  return o;
}

References robot_references(const std::vector<std::string>& robot_joints,
                            const std::vector<Eigen::VectorXd>& postures) {
  References refs;
  refs.robot_joints = robot_joints;
  for (const Eigen::VectorXd& q : postures) {
    ReferencePosture p;
    p.robot.joints = q;
    refs.postures.push_back(std::move(p));
  }
  return refs;
}

void write_references(const std::string& path, const References& references) {
  std::string error;
  if (!write_file_atomically(path, format_references(references), error))
    throw InputError(error + " (the references file)");
}

}  // namespace ergolift::scenario
