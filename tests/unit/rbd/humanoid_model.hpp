#pragma once
// A 32-joint humanoid-like tree (6 per leg, 3 torso, 3 neck, 7 per arm) in the format of
// the generated models, built at compile time from a table. Mostly axis-aligned joints with
// some rotated joint frames and full inertia tensors, like URDF robots. Sizes and masses are
// plausible but not those of a real robot; used for benchmarks and allocation tests.
#include <array>

#include "ergolift/contract/model.hpp"

namespace ergolift::rbd::test_models {
namespace humanoid_detail {

struct BodySpec {
  int parent;
  int axis;  // 0, 1, 2: +x, +y, +z; -1 for the base
  double x, y, z;  // joint origin in the parent at s = 0
  bool rotated;    // joint frame turned about x (cos 0.8, sin 0.6)
  double mass;
};

// clang-format off
inline constexpr std::array<BodySpec, 33> bodies{{
  {-1, -1, 0.0, 0.0, 0.0, false, 10.0},                                        // 0 pelvis
  {0, 1, 0.0, 0.1, -0.05, false, 1.0}, {1, 0, 0.0, 0.0, 0.0, false, 1.0},        // 1-6 left leg
  {2, 2, 0.0, 0.0, -0.2, false, 3.0}, {3, 1, 0.0, 0.0, -0.2, false, 2.5},
  {4, 1, 0.0, 0.0, -0.4, false, 0.8}, {5, 0, 0.0, 0.0, 0.0, false, 0.7},
  {0, 1, 0.0, -0.1, -0.05, false, 1.0}, {7, 0, 0.0, 0.0, 0.0, false, 1.0},       // 7-12 right leg
  {8, 2, 0.0, 0.0, -0.2, false, 3.0}, {9, 1, 0.0, 0.0, -0.2, false, 2.5},
  {10, 1, 0.0, 0.0, -0.4, false, 0.8}, {11, 0, 0.0, 0.0, 0.0, false, 0.7},
  {0, 1, 0.0, 0.0, 0.1, false, 1.5}, {13, 0, 0.0, 0.0, 0.0, false, 1.5},         // 13-15 torso
  {14, 2, 0.0, 0.0, 0.05, false, 8.0},
  {15, 1, 0.0, 0.0, 0.35, false, 0.3}, {16, 2, 0.0, 0.0, 0.0, false, 0.3},       // 16-18 neck, head
  {17, 0, 0.0, 0.0, 0.05, false, 2.0},
  {15, 1, 0.0, 0.15, 0.3, true, 0.5}, {19, 0, 0.0, 0.0, 0.0, false, 0.5},        // 19-25 left arm
  {20, 2, 0.0, 0.0, -0.1, false, 1.0}, {21, 1, 0.0, 0.0, -0.15, false, 0.8},
  {22, 2, 0.0, 0.0, -0.1, false, 0.5}, {23, 0, 0.0, 0.0, 0.0, false, 0.2},
  {24, 1, 0.0, 0.0, -0.1, false, 0.3},
  {15, 1, 0.0, -0.15, 0.3, true, 0.5}, {26, 0, 0.0, 0.0, 0.0, false, 0.5},       // 26-32 right arm
  {27, 2, 0.0, 0.0, -0.1, false, 1.0}, {28, 1, 0.0, 0.0, -0.15, false, 0.8},
  {29, 2, 0.0, 0.0, -0.1, false, 0.5}, {30, 0, 0.0, 0.0, 0.0, false, 0.2},
  {31, 1, 0.0, 0.0, -0.1, false, 0.3},
}};
// clang-format on

template <class T, class F>
constexpr std::array<T, 33> per_body(F f) {
  std::array<T, 33> out{};
  for (int b = 0; b < 33; ++b) out[b] = f(bodies[b], b);
  return out;
}

}  // namespace humanoid_detail

struct Humanoid32 {
  static constexpr bool floating_base = true;
  static constexpr int n_bodies = 33, n_joints = 32, nv = 38, n_frames = 6;
  static constexpr auto parent = humanoid_detail::per_body<int>([](const auto& s, int) { return s.parent; });
  static constexpr auto joint_type = humanoid_detail::per_body<JointType>(
      [](const auto& s, int) { return s.axis < 0 ? JointType::base : JointType::revolute; });
  static constexpr auto joint_axis = humanoid_detail::per_body<Vec3>([](const auto& s, int) {
    Vec3 a{0.0, 0.0, 0.0};
    if (s.axis >= 0) a[s.axis] = 1.0;
    return a;
  });
  static constexpr auto R_PB0 = humanoid_detail::per_body<Mat3>([](const auto& s, int) {
    return s.rotated ? Mat3{1, 0, 0, 0, 0.8, -0.6, 0, 0.6, 0.8} : Mat3{1, 0, 0, 0, 1, 0, 0, 0, 1};
  });
  static constexpr auto p_PB0 = humanoid_detail::per_body<Vec3>([](const auto& s, int) { return Vec3{s.x, s.y, s.z}; });
  static constexpr auto mass = humanoid_detail::per_body<double>([](const auto& s, int) { return s.mass; });
  static constexpr auto p_BC = humanoid_detail::per_body<Vec3>(
      [](const auto&, int b) { return Vec3{0.01 * (b % 3), -0.005 * (b % 2), b == 0 ? 0.05 : -0.04}; });
  static constexpr auto I_C = humanoid_detail::per_body<Sym3>([](const auto& s, int b) {
    const double k = 0.02 * s.mass;
    // Every third body has products of inertia, as URDF links often do.
    return b % 3 == 0 ? Sym3{k, 1.1 * k, 0.6 * k, 0.05 * k, -0.03 * k, 0.02 * k} : Sym3{k, 1.1 * k, 0.6 * k, 0.0, 0.0, 0.0};
  });
  static constexpr std::array<int, 6> frame_body{6, 12, 25, 32, 18, 0};  // soles, hands, head, pelvis
  static constexpr std::array<Mat3, 6> R_BF{{{1, 0, 0, 0, 1, 0, 0, 0, 1},
                                             {1, 0, 0, 0, 1, 0, 0, 0, 1},
                                             {0, 0, 1, 0, 1, 0, -1, 0, 0},
                                             {0, 0, 1, 0, 1, 0, -1, 0, 0},
                                             {1, 0, 0, 0, 1, 0, 0, 0, 1},
                                             {1, 0, 0, 0, 1, 0, 0, 0, 1}}};
  static constexpr std::array<Vec3, 6> p_BF{{{0.03, 0.0, -0.08},
                                             {0.03, 0.0, -0.08},
                                             {0.0, 0.0, -0.08},
                                             {0.0, 0.0, -0.08},
                                             {0.0, 0.0, 0.1},
                                             {0.0, 0.0, 0.0}}};
  static constexpr double total_mass = [] {
    double m = 0.0;
    for (const auto& s : humanoid_detail::bodies) m += s.mass;
    return m;
  }();
  static constexpr Vec3 gravity{0.0, 0.0, -9.81};
};

}  // namespace ergolift::rbd::test_models
