#pragma once
// The estimated human state as the robot's tick sees it: one fixed-size sample, the
// C++ twin of ergolift_msgs::msg::dds_::HumanState_ (human_state.idl). Plain data,
// trivially copyable, so it can cross the lock-free hand-off (handoff/seqlock.hpp).
//
// Conventions (DESIGN.md): SI units, radians, mixed velocity representation. Every vector
// is in the inertial frame I of the estimator (z up). Wrenches are [f; tau] at the origin
// of the named frame, oriented as I.
#include <array>
#include <cmath>
#include <cstdint>

namespace ergolift::msg {

inline constexpr int kMaxHumanJoints = 48;
inline constexpr int kShoeWrenches = 4;  // l_front, l_rear, r_front, r_rear

enum class ShoeWrench : int { l_front = 0, l_rear = 1, r_front = 2, r_rear = 3 };

// Bits of HumanState::flags.
enum HumanStateFlag : std::uint32_t {
  kLeftFootContact = 1u << 0,
  kRightFootContact = 1u << 1,
  kShoesValid = 1u << 2,          // the shoe wrenches of this sample were measured
  kEstimateDegraded = 1u << 3,    // some sensors of this sample were invalid or missing
};

struct HumanState {
  std::uint64_t sequence_number = 0;         // increments by one per published sample
  std::int64_t source_stamp_ns = 0;    // time of the measurement (recording clock)
  std::int64_t publish_stamp_ns = 0;   // CLOCK_REALTIME when the publisher wrote it
  std::uint32_t flags = 0;             // HumanStateFlag bits
  std::uint32_t n_joints = 0;          // <= kMaxHumanJoints
  std::array<double, 3> p_IB{};        // pelvis position (m)
  std::array<double, 4> quat_IB{1, 0, 0, 0};  // pelvis orientation, w first
  std::array<double, 3> v_IB{};        // pelvis origin velocity (m/s)
  std::array<double, 3> omega_IB{};    // pelvis angular velocity (rad/s)
  std::array<double, kMaxHumanJoints> s{};      // joint positions (rad)
  std::array<double, kMaxHumanJoints> s_dot{};  // joint velocities (rad/s)
  std::array<std::array<double, 6>, kShoeWrenches> shoe_wrench{};  // [f; tau] at each shoe FT frame
  std::array<double, 3> p_IG{};        // centre of mass (m)
  std::array<double, 6> momentum_rate_G{};  // d/dt [linear; angular about G] (N, N m)
  double ik_residual = 0.0;            // weighted residual of the velocity solve
};

// Why a sample was rejected; explicit values, reported as counts by the reader.
enum class HumanStateCheck : std::uint8_t {
  ok = 0,
  too_many_joints = 1,
  not_finite = 2,
  quaternion_not_unit = 3,
  out_of_range = 4,   // a position, velocity or force beyond the plausible bounds below
};

// Plausibility bounds for a sample from a person (generous: they reject garbage, not motion).
struct HumanStateBounds {
  double max_position = 100.0;          // |p_IB|, |p_IG| (m)
  double max_linear_velocity = 20.0;    // m/s
  double max_angular_velocity = 50.0;   // rad/s, base and joints
  double max_joint_angle = 2.0 * 3.141592653589793;  // rad
  double max_force = 1.0e4;             // N per wrench component
  double max_torque = 2.0e3;            // N m per wrench component
  double quaternion_tolerance = 1.0e-3; // | |q| - 1 |
};

[[nodiscard]] inline HumanStateCheck check(const HumanState& x,
                                           const HumanStateBounds& b = {}) noexcept {
  if (x.n_joints > static_cast<std::uint32_t>(kMaxHumanJoints)) return HumanStateCheck::too_many_joints;
  auto finite = [](auto const& a, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(a[i])) return false;
    return true;
  };
  if (!finite(x.p_IB, 3) || !finite(x.quat_IB, 4) || !finite(x.v_IB, 3) || !finite(x.omega_IB, 3) ||
      !finite(x.s, x.n_joints) || !finite(x.s_dot, x.n_joints) || !finite(x.p_IG, 3) ||
      !finite(x.momentum_rate_G, 6) || !std::isfinite(x.ik_residual))
    return HumanStateCheck::not_finite;
  for (const auto& w : x.shoe_wrench)
    if (!finite(w, 6)) return HumanStateCheck::not_finite;
  const double qn = std::sqrt(x.quat_IB[0] * x.quat_IB[0] + x.quat_IB[1] * x.quat_IB[1] +
                              x.quat_IB[2] * x.quat_IB[2] + x.quat_IB[3] * x.quat_IB[3]);
  if (std::abs(qn - 1.0) > b.quaternion_tolerance) return HumanStateCheck::quaternion_not_unit;
  auto within = [](auto const& a, std::size_t first, std::size_t n, double limit) {
    for (std::size_t i = first; i < first + n; ++i)
      if (std::abs(a[i]) > limit) return false;
    return true;
  };
  if (!within(x.p_IB, 0, 3, b.max_position) || !within(x.p_IG, 0, 3, b.max_position) ||
      !within(x.v_IB, 0, 3, b.max_linear_velocity) || !within(x.omega_IB, 0, 3, b.max_angular_velocity) ||
      !within(x.s, 0, x.n_joints, b.max_joint_angle) || !within(x.s_dot, 0, x.n_joints, b.max_angular_velocity))
    return HumanStateCheck::out_of_range;
  for (const auto& w : x.shoe_wrench)
    if (!within(w, 0, 3, b.max_force) || !within(w, 3, 3, b.max_torque)) return HumanStateCheck::out_of_range;
  return HumanStateCheck::ok;
}

}  // namespace ergolift::msg
