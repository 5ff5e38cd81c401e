#pragma once
// The scenario file (models/scenarios/*.yaml): which URDFs, which joints are driven or
// held, which frames touch what, and the controller's parameters with the paper's values
// as defaults. The format is documented in models/scenarios/README.md.
#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ergolift::codegen {

// Every loader error carries one line: "<file>: <field>: <what is wrong> (<value>)".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ExtraFrame {            // a frame the scenario adds to a URDF link
  std::string name;
  std::string link;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
};

struct AgentSpec {
  std::string name;            // robot, human or object
  std::string urdf;            // absolute path (resolved against the scenario's folder)
  std::string base;            // base link
  bool floating_base = true;
  std::vector<std::string> driven_joints;
  std::vector<std::pair<std::string, double>> held_joints;  // in file order
  std::vector<ExtraFrame> frames;
  std::optional<double> mass;  // rescales the URDF's inertias to this total mass
};

enum class ContactKind { foot, grasp };

struct Contact {
  std::string name;
  ContactKind kind = ContactKind::foot;
  std::string agent;           // the agent that owns the contact frame
  std::string frame;
  // foot: against the ground; grasp: against a frame of another agent (the handle)
  std::string other_agent;     // empty for the ground
  std::string other_frame;
  double friction = 1.0 / 3.0;             // static friction coefficient
  double torsional_friction = 1.0 / 75.0;  // yaw torque per unit normal force (m)
  double min_normal_force = 10.0;          // N
  std::array<double, 2> sole_x{-0.07, 0.12};   // CoP rectangle in the contact frame (m)
  std::array<double, 2> sole_y{-0.045, 0.05};
  // grasp: direction of the compression the hand applies, in the object's handle frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  // grasp: rigid (the hand's pose is fixed to the handle: a 6-axis wrench) or point (the
  // hand holds the handle at a point and may turn about it: a force, no moment)
  bool point_hold = false;
};

struct Scenario {
  std::string path;            // the scenario file
  std::string name;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  std::vector<AgentSpec> agents;
  std::vector<Contact> contacts;
  // Controller and planner parameters: name -> values, every one with a default.
  std::map<std::string, std::vector<double>> parameters;

  const AgentSpec* find_agent(const std::string& name) const;
  double parameter(const std::string& name) const;  // a scalar parameter
};

// Reads and validates a scenario; throws InputError with one clear line.
Scenario load_scenario(const std::string& path);

// The parameters every scenario has, with the paper's values as defaults.
const std::map<std::string, std::vector<double>>& default_parameters();

}  // namespace ergolift::codegen
