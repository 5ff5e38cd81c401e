#pragma once
// The scenario (models/scenarios/*.yaml): which URDFs, which joints are driven or held,
// which frames touch what, and the controller's and planner's parameters, every one with
// its default from scenario/defaults.hpp. The one home of the scenario's schema: the
// generator, the planner, the simulator and the robot computer's setup all read scenarios
// through load_scenario() and nothing else. The format: models/scenarios/README.md.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ergolift/contract/contacts.hpp"
#include "ergolift/input_error.hpp"
#include "ergolift/scenario/parameters.hpp"

namespace ergolift::scenario {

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

using control::ContactKind;

// A contact: who touches what, and its description (kind, friction, centre-of-pressure
// rectangle, least normal force, a grasp's compression direction and hold), from which
// control::cone_parameters() gives its cone.
struct Contact : control::ContactDescription {
  std::string name;
  std::string agent;           // the agent that owns the contact frame
  std::string frame;
  // foot: against the ground; grasp: against a frame of another agent (the handle)
  std::string other_agent;     // empty for the ground
  std::string other_frame;
};

struct Scenario {
  std::string path;            // the scenario file
  std::string name;
  Eigen::Vector3d gravity{defaults::gravity[0], defaults::gravity[1], defaults::gravity[2]};
  std::vector<AgentSpec> agents;
  std::vector<Contact> contacts;
  // Controller and planner parameters, every one with a default.
  ParameterSet parameters;

  const AgentSpec* find_agent(const std::string& name) const;
  double parameter(const std::string& name) const;  // a scalar parameter
};

// Reads and validates a scenario; throws InputError with one clear line.
Scenario load_scenario(const std::string& path);

}  // namespace ergolift::scenario
