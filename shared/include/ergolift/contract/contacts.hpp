#pragma once
// The contract between the generator, the planner and the controller about contacts: how
// the agents of a scenario touch each other (the constexpr topology the generator emits
// into scenario.hpp), what the scenario says of each contact (its description), and the one
// map from that description to the contact wrench cone's parameters.
//
// Header-only and constexpr; the cone's rows themselves are built in
// firmware/core/include/ergolift/control/contact_cone.hpp.
#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/scenario/defaults.hpp"

namespace ergolift::control {

enum class Agent : std::uint8_t { robot = 0, human = 1, object = 2 };
enum class ContactKind : std::uint8_t { foot = 0, grasp = 1 };

struct ContactTopology {
  ContactKind kind;
  Agent agent;        // the agent whose frame touches (robot or human)
  int frame;          // its frame index
  int object_frame;   // grasp: the handle frame on the object; foot: -1
};

// Rows of one contact's wrench cone (contact_cone.hpp): Caron's 16, the least normal
// force and the two torsional-friction bounds.
inline constexpr int kConeRows = 19;

// What a scenario says of one contact (models/scenarios/README.md, `contacts:`).
struct ContactDescription {
  ContactKind kind = ContactKind::foot;
  double friction = scenario::defaults::friction;
  double torsional_friction = scenario::defaults::torsional_friction;
  double min_normal_force = scenario::defaults::foot_min_normal_force;
  std::array<double, 2> sole_x = scenario::defaults::sole_x;  // CoP rectangle, contact frame
  std::array<double, 2> sole_y = scenario::defaults::sole_y;
  // grasp: the unit direction of the compression the hand applies, in the handle frame
  std::array<double, 3> normal = scenario::defaults::grasp_normal;
  // grasp: held at a point (a force, no moment) rather than rigidly (a 6-axis wrench)
  bool point_hold = false;
};

// The parameters of one contact's wrench cone.
struct ConeParameters {
  double friction = scenario::defaults::friction;                      // mu
  double torsional_friction = scenario::defaults::torsional_friction;  // |tau_z| <= mu_t f_z
  double min_normal_force = scenario::defaults::foot_min_normal_force;  // N
  double x_min = scenario::defaults::sole_x[0], x_max = scenario::defaults::sole_x[1];
  double y_min = scenario::defaults::sole_y[0], y_max = scenario::defaults::sole_y[1];
};

constexpr ConeParameters cone_parameters(const ContactDescription& c) noexcept {
  return {c.friction,  c.torsional_friction, c.min_normal_force, c.sole_x[0],
          c.sole_x[1], c.sole_y[0],          c.sole_y[1]};
}

// The cone's frame in the frame it is attached to. A foot's cone is its sole frame. A
// grasp's cone is the object's handle frame turned so that its z points opposite to the
// compression direction: out of the object, into the hand.
inline Eigen::Matrix3d R_handle_cone(const ContactDescription& c) {
  if (c.kind == ContactKind::foot) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d n(c.normal[0], c.normal[1], c.normal[2]);
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), -n).toRotationMatrix();
}

}  // namespace ergolift::control
