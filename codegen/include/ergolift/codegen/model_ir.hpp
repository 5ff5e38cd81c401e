#pragma once
// The model IR: one agent's rigid-body tree after the generator has merged fixed
// joints, frozen held joints and expressed every inertia in its body frame. It is what
// the emitter writes as a constexpr model, and what other host code (the MuJoCo world,
// the planner's checks, the tests) builds from, so that every consumer sees one model.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ergolift/contract/model.hpp"
#include "ergolift/scenario/defaults.hpp"

namespace ergolift::codegen {

struct SpatialInertia {
  double mass = 0.0;
  Eigen::Vector3d p_BC = Eigen::Vector3d::Zero();   // centre of mass in the body frame
  Eigen::Matrix3d I_C = Eigen::Matrix3d::Zero();    // about the CoM, body axes
};

struct Body {
  std::string name;                 // the URDF link that owns the body (others merged in)
  int parent = -1;                  // index into ModelIR::bodies; -1 for the base
  rbd::JointType joint_type = rbd::JointType::base;
  std::string joint_name;           // URDF joint moving this body (empty for the base)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in this body's frame
  Eigen::Isometry3d X_PB0 = Eigen::Isometry3d::Identity();  // pose in parent at s = 0
  rbd::JointLimits limits{0, 0, 0, 0};
  SpatialInertia inertia;
  std::vector<std::string> merged_links;  // URDF links rigidly merged into this body
};

// A named frame rigidly attached to a body (URDF links merged away, or scenario sites).
struct Frame {
  std::string name;
  int body = 0;
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
};

// A joint the scenario holds at a fixed value: folded into a fixed transform.
struct HeldJoint {
  std::string name;
  double value = 0.0;
};

struct ModelIR {
  std::string name;         // the agent's name in the scenario: robot, human, object
  std::string urdf_path;
  std::string base_link;
  bool floating_base = true;
  Eigen::Vector3d gravity{scenario::defaults::gravity[0], scenario::defaults::gravity[1],
                          scenario::defaults::gravity[2]};
  std::vector<Body> bodies;           // topological order, bodies[0] is the base
  std::vector<Frame> frames;          // every URDF link, plus scenario-defined frames
  std::vector<HeldJoint> held_joints;

  int n_joints() const { return static_cast<int>(bodies.size()) - 1; }
  int nv() const { return n_joints() + (floating_base ? 6 : 0); }
  double total_mass() const;
  int find_frame(const std::string& name) const;  // -1 when absent
  int find_joint(const std::string& name) const;  // body index, -1 when absent
};

}  // namespace ergolift::codegen
