#pragma once
// The contract between the code generator and the rigid-body algorithms.
//
// A generated model is a struct with only static constexpr members (see
// codegen/emit_model.cpp). Body 0 is the base; every other body b has exactly one
// one-degree-of-freedom joint that connects it to parent[b] < b (topological order).
// Fixed joints have been merged and held joints frozen by the generator, so every joint
// here is driven. Velocity layout (mixed representation, see DESIGN.md):
//   floating base: nu = [v_IB (3, inertial frame); omega_IB (3, inertial frame); s_dot]
//   fixed base:    nu = s_dot
// Joint b moves body b and has velocity index dof_offset + b - 1.
//
// Required members (NB = n_bodies, NJ = n_joints = NB - 1, NF = n_frames):
//   bool floating_base; int n_bodies, n_joints, nv, n_frames;
//   std::array<int, NB> parent;                       parent[0] == -1
//   std::array<JointType, NB> joint_type;             joint_type[0] == JointType::base
//   std::array<Vec3, NB> joint_axis;                  unit axis in the body frame
//   std::array<Mat3, NB> R_PB0; std::array<Vec3, NB> p_PB0;
//                                                     pose of body b in its parent at s = 0
//   std::array<double, NB> mass; std::array<Vec3, NB> p_BC (centre of mass in body b);
//   std::array<Sym3, NB> I_C (inertia about the CoM, body axes);
//   std::array<int, NF> frame_body; std::array<Mat3, NF> R_BF; std::array<Vec3, NF> p_BF;
//   double total_mass; Vec3 gravity (inertial frame).
#include <array>
#include <cstdint>

namespace ergolift::rbd {

enum class JointType : std::uint8_t { base = 0, revolute = 1, prismatic = 2 };

// Plain aggregates so that generated models stay constexpr (Eigen types are not literal).
using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;   // row-major
using Sym3 = std::array<double, 6>;   // xx, yy, zz, xy, xz, yz

// Position and velocity limits of one joint, in SI units (rad, m, rad/s, N·m).
struct JointLimits {
  double lower;
  double upper;
  double velocity;
  double effort;
};

}  // namespace ergolift::rbd
