#pragma once
// Model IR -> MJCF text. The MuJoCo model is built from the same IR the generator emits,
// never from meshes, so that it can serve as an oracle for the generated kernels and as
// the base of the simulated world (ground, contacts and actuators are added on top
// through MjcfOptions).
//
// What is written, per agent (names are prefixed "<agent>/"):
//   - one <body> per IR body, nested as in the IR, with pos/quat = X_PB0;
//   - a <freejoint> on the base of a floating-base agent; a fixed-base agent's base is
//     welded to the world at MjcfOptions::base_poses (identity by default);
//   - a hinge (revolute) or slide (prismatic) joint per IR joint, axis as in the IR,
//     unlimited, no damping, armature or friction;
//   - <inertial pos=p_BC mass quat diaginertia> with the IR's values: I_C's principal
//     moments and axes are computed here to rounding (MuJoCo 2.2.2's own diagonalization
//     of fullinertia leaves relative errors near 1e-8); the <compiler> takes no inertia
//     from geoms and neither bounds nor balances inertias;
//   - a <site> per IR frame, named "<agent>/<frame>" (except on merged massless bodies);
//   - no geoms (the oracle needs no collision geometry).
//
// Massless links. MuJoCo 2.2.2 refuses a moving body whose mass or inertia is below
// mjMINVAL, even when its children carry mass. A moving IR body with exactly zero mass and
// inertia that has exactly one child is therefore merged with that child (repeatedly, down
// to the first body with mass, the group's tail) into one MuJoCo body that carries all
// their joints and has the tail's frame, inertia and name. MuJoCo applies the joints of a
// body in order, each about its anchor `pos` and `axis` in the body frame as moved by the
// joints before it, after the body offset. With X_kT the pose at s = 0 of the tail in the
// frame of member k (product of the X_PB0 from k's child to the tail):
//   X_P1 R1 X_12 R2 X_23 R3 = X_P1 X_1T [X_1Tᵀ R1 X_1T] [X_2Tᵀ R2 X_2T] R3   (Xᵀ: inverse),
// so the body offset is X_P1 X_1T and joint k is written with pos = p(X_kT⁻¹) and
// axis = R(X_kT⁻¹) a_k. This is exact. A frame on a merged massless body moves with the
// joints after it, so it gets no site (its pose is computed from the tail's, see
// mujoco_model.hpp). A massless moving body with no child or several children cannot be
// merged exactly; building throws std::invalid_argument naming it (its joint would also
// make M singular).
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ergolift/codegen/model_ir.hpp"

namespace ergolift::sim {

struct MjcfOptions {
  std::string model_name = "ergolift";
  double timestep = 0.001;  // s
  // Per agent, in the order given: the weld pose of a fixed base, or the initial pose
  // (qpos0) of a floating base. Missing entries are the identity.
  std::vector<Eigen::Isometry3d> base_poses;
  bool frame_sites = true;        // a site per IR frame
  bool joint_ranges = false;      // write the IR's position limits as joint ranges
                                  // (joints with infinite or empty limits stay unlimited)
  // Extra MJCF, inserted verbatim: inside <worldbody> before the agents (ground, lights),
  // and inside <mujoco> after <worldbody> (contact, actuator, sensor, equality sections).
  std::string worldbody_extra;
  std::string model_extra;
};

// Where one agent's IR lives in the MJCF text (resolved to ids by index_agent()).
struct MjcfAgentLayout {
  std::string agent;
  bool floating_base = true;
  std::string free_joint;                  // empty for a fixed base
  std::vector<std::string> mj_body;        // per IR body: the MuJoCo body that carries it
  std::vector<int> tail;                   // per IR body: the last IR body of its group,
                                           // whose frame the MuJoCo body has
  std::vector<Eigen::Isometry3d> X_BT;     // per IR body: the tail's pose in it at s = 0
  std::vector<std::string> mj_joint;       // per IR body (empty for the base)
  std::vector<std::string> site;           // per IR frame (empty: no site)
};

struct MjcfDocument {
  std::string xml;
  std::vector<MjcfAgentLayout> agents;  // in the order of the IRs given
};

// Builds the MJCF of several agents in one world. All IRs must have the same gravity.
// Throws std::invalid_argument with one line naming the agent and body on bad input.
MjcfDocument build_mjcf(const std::vector<const codegen::ModelIR*>& irs,
                        const MjcfOptions& options = {});

// The MJCF text alone.
std::string mjcf_from_ir(const std::vector<const codegen::ModelIR*>& irs,
                         const MjcfOptions& options = {});

}  // namespace ergolift::sim
