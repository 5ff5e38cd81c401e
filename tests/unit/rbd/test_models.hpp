#pragma once
// Hand-written models in the format of the generated ones (ergolift/rbd/model.hpp).
#include <array>

#include "ergolift/contract/model.hpp"

namespace ergolift::rbd::test_models {

// A free-floating box: one body, no joints.
struct FreeBox {
  static constexpr bool floating_base = true;
  static constexpr int n_bodies = 1, n_joints = 0, nv = 6, n_frames = 2;
  static constexpr std::array<int, 1> parent{-1};
  static constexpr std::array<JointType, 1> joint_type{JointType::base};
  static constexpr std::array<Vec3, 1> joint_axis{{{0.0, 0.0, 0.0}}};
  static constexpr std::array<Mat3, 1> R_PB0{{{1, 0, 0, 0, 1, 0, 0, 0, 1}}};
  static constexpr std::array<Vec3, 1> p_PB0{{{0.0, 0.0, 0.0}}};
  static constexpr std::array<double, 1> mass{4.0};
  static constexpr std::array<Vec3, 1> p_BC{{{0.05, -0.02, 0.1}}};
  static constexpr std::array<Sym3, 1> I_C{{{0.06, 0.08, 0.05, 0.004, -0.003, 0.002}}};
  static constexpr std::array<int, 2> frame_body{0, 0};
  static constexpr std::array<Mat3, 2> R_BF{{{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0.8, -0.36, 0.48, 0.6, 0.48, -0.64, 0.0, 0.8, 0.6}}};
  static constexpr std::array<Vec3, 2> p_BF{{{0.0, 0.0, 0.0}, {0.2, 0.15, -0.1}}};
  static constexpr double total_mass = 4.0;
  static constexpr Vec3 gravity{0.0, 0.0, -9.81};
};

// Fixed-base double pendulum swinging about y in the x-z plane; links hang along -z at s = 0.
struct DoublePendulum {
  static constexpr double l1 = 0.7, lc1 = 0.3, lc2 = 0.4, m1 = 2.0, m2 = 1.5, Iy1 = 0.05, Iy2 = 0.03;
  static constexpr bool floating_base = false;
  static constexpr int n_bodies = 3, n_joints = 2, nv = 2, n_frames = 2;
  static constexpr std::array<int, 3> parent{-1, 0, 1};
  static constexpr std::array<JointType, 3> joint_type{JointType::base, JointType::revolute, JointType::revolute};
  static constexpr std::array<Vec3, 3> joint_axis{{{0, 0, 0}, {0, 1, 0}, {0, 1, 0}}};
  static constexpr std::array<Mat3, 3> R_PB0{{{1, 0, 0, 0, 1, 0, 0, 0, 1}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {1, 0, 0, 0, 1, 0, 0, 0, 1}}};
  static constexpr std::array<Vec3, 3> p_PB0{{{0, 0, 0}, {0, 0, 0}, {0, 0, -l1}}};
  static constexpr std::array<double, 3> mass{0.0, m1, m2};
  static constexpr std::array<Vec3, 3> p_BC{{{0, 0, 0}, {0, 0, -lc1}, {0, 0, -lc2}}};
  static constexpr std::array<Sym3, 3> I_C{{{0, 0, 0, 0, 0, 0}, {0.01, Iy1, 0.01, 0, 0, 0}, {0.01, Iy2, 0.01, 0, 0, 0}}};
  static constexpr std::array<int, 2> frame_body{1, 2};
  static constexpr std::array<Mat3, 2> R_BF{{{1, 0, 0, 0, 1, 0, 0, 0, 1}, {1, 0, 0, 0, 1, 0, 0, 0, 1}}};
  static constexpr std::array<Vec3, 2> p_BF{{{0, 0, -l1}, {0, 0, -0.9}}};
  static constexpr double total_mass = m1 + m2;
  static constexpr Vec3 gravity{0.0, 0.0, -9.81};
};

// Floating-base branched tree: general and axis-aligned (also negative) revolute axes, a
// prismatic joint, rotated joint frames, offsets, full inertia tensors and a massless body.
//   0 base ─┬─ 1 (rev, general) ─┬─ 2 (rev, -y)
//           │                    └─ 5 (rev, general) ── 6 (rev z, massless) ── 7 (rev x)
//           └─ 3 (prismatic, general) ── 4 (rev, x)
struct BranchedTree {
  static constexpr bool floating_base = true;
  static constexpr int n_bodies = 8, n_joints = 7, nv = 13, n_frames = 5;
  static constexpr std::array<int, 8> parent{-1, 0, 1, 0, 3, 1, 5, 6};
  static constexpr std::array<JointType, 8> joint_type{
      JointType::base,      JointType::revolute, JointType::revolute, JointType::prismatic,
      JointType::revolute,  JointType::revolute, JointType::revolute, JointType::revolute};
  static constexpr std::array<Vec3, 8> joint_axis{{{0, 0, 0},
                                                   {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0},
                                                   {0, -1, 0},
                                                   {0.6, 0.0, 0.8},
                                                   {1, 0, 0},
                                                   {0.0, 0.6, -0.8},
                                                   {0, 0, 1},
                                                   {1, 0, 0}}};
  static constexpr std::array<Mat3, 8> R_PB0{{{1, 0, 0, 0, 1, 0, 0, 0, 1},
                                              {0.8, -0.6, 0, 0.6, 0.8, 0, 0, 0, 1},
                                              {1, 0, 0, 0, 0.6, -0.8, 0, 0.8, 0.6},
                                              {0.8, -0.36, 0.48, 0.6, 0.48, -0.64, 0.0, 0.8, 0.6},
                                              {1, 0, 0, 0, 1, 0, 0, 0, 1},
                                              {0.6, 0, 0.8, 0, 1, 0, -0.8, 0, 0.6},
                                              {1, 0, 0, 0, 1, 0, 0, 0, 1},
                                              {0, -1, 0, 1, 0, 0, 0, 0, 1}}};
  static constexpr std::array<Vec3, 8> p_PB0{{{0, 0, 0},
                                              {0.1, 0.2, 0.3},
                                              {0.0, 0.0, 0.35},
                                              {-0.1, 0.05, -0.2},
                                              {0.0, 0.0, -0.3},
                                              {0.05, -0.25, 0.1},
                                              {0.2, 0.0, 0.0},
                                              {0.0, 0.0, 0.0}}};
  static constexpr std::array<double, 8> mass{8.0, 2.0, 1.2, 1.5, 0.8, 1.0, 0.0, 0.5};
  static constexpr std::array<Vec3, 8> p_BC{{{0.02, 0.01, 0.1},
                                             {0.0, 0.05, 0.15},
                                             {0.01, 0.0, 0.2},
                                             {0.0, 0.0, -0.1},
                                             {0.02, -0.01, -0.15},
                                             {0.1, 0.0, 0.02},
                                             {0.0, 0.0, 0.0},
                                             {0.0, 0.0, 0.0}}};
  static constexpr std::array<Sym3, 8> I_C{{{0.3, 0.25, 0.2, 0.01, -0.02, 0.015},
                                            {0.02, 0.03, 0.01, 0.001, 0.002, -0.001},
                                            {0.015, 0.012, 0.004, 0.0, 0.001, 0.0},
                                            {0.01, 0.01, 0.005, 0, 0, 0},
                                            {0.006, 0.007, 0.002, -0.0005, 0.0, 0.0003},
                                            {0.004, 0.01, 0.01, 0.0, 0.0, 0.001},
                                            {0, 0, 0, 0, 0, 0},
                                            {0.002, 0.001, 0.001, 0, 0, 0}}};
  static constexpr std::array<int, 5> frame_body{0, 2, 4, 7, 5};
  static constexpr std::array<Mat3, 5> R_BF{{{1, 0, 0, 0, 1, 0, 0, 0, 1},
                                             {0.8, -0.6, 0, 0.6, 0.8, 0, 0, 0, 1},
                                             {1, 0, 0, 0, 1, 0, 0, 0, 1},
                                             {0.8, -0.36, 0.48, 0.6, 0.48, -0.64, 0.0, 0.8, 0.6},
                                             {1, 0, 0, 0, 1, 0, 0, 0, 1}}};
  static constexpr std::array<Vec3, 5> p_BF{{{0.1, 0.0, -0.1},
                                             {0.0, 0.05, 0.4},
                                             {0.03, 0.0, -0.3},
                                             {0.1, 0.1, 0.0},
                                             {0.0, 0.0, 0.0}}};
  static constexpr double total_mass = 15.0;
  static constexpr Vec3 gravity{0.0, 0.0, -9.81};
};

// The same tree on a fixed base (the base pose comes from the configuration).
struct FixedBranchedTree : BranchedTree {
  static constexpr bool floating_base = false;
  static constexpr int nv = BranchedTree::n_joints;
};

}  // namespace ergolift::rbd::test_models
