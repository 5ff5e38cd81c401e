#pragma once
// The person's state as `ergolift stream` publishes it (msg::HumanState, over DDS) into the
// controller's inputs: the base pose and twist, the joints, the momentum rate, and the shoe
// wrenches carried from the shoes' force-torque frames to the sole frames of the person's
// foot contacts (each shoe feeds the foot contact on the same body of the model):
//   f_sole = Σ f_ft,   τ_sole = Σ τ_ft + (p_ft − p_sole) × f_ft   (inertial axes).
// The message's person must be the scenario's (its joint count checked). Allocation-free.
#include <array>
#include <cstdint>
#include <string_view>

#include <Eigen/Geometry>

#include "ergolift/contract/contacts.hpp"
#include "ergolift/contract/model_lookup.hpp"
#include "ergolift/control/io.hpp"
#include "ergolift/msg/human_state.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"

namespace ergolift::control {

enum class HumanInputStatus : std::uint8_t {
  ok = 0,
  joint_count = 1,   // the message's person has another number of joints
  no_shoes = 2,      // the sample carries no measured shoe wrenches (kept: the previous ones)
};

// The shoes' force-torque frames of the scenario's person, in the message's order (left
// front, left rear, right front, right rear), and the foot contact each one feeds.
struct ShoeFrames {
  std::array<int, msg::kShoeWrenches> frame{-1, -1, -1, -1};
  std::array<int, msg::kShoeWrenches> foot{-1, -1, -1, -1};  // index among the person's foot contacts
};

// Setup: the frames by name. False when one is not a frame of the person's model or lies on
// no body of a foot contact.
template <class S>
bool find_shoe_frames(const std::array<std::string_view, msg::kShoeWrenches>& names, ShoeFrames& out) noexcept {
  using Human = typename S::Human;
  for (int k = 0; k < msg::kShoeWrenches; ++k) {
    out.frame[k] = rbd::frame_index<Human>(names[static_cast<std::size_t>(k)]);
    if (out.frame[k] < 0) return false;
    int foot = 0;
    out.foot[k] = -1;
    for (const auto& c : S::contacts) {
      if (c.agent != Agent::human || c.kind != ContactKind::foot) continue;
      if (Human::frame_body[static_cast<std::size_t>(c.frame)] == Human::frame_body[static_cast<std::size_t>(out.frame[k])])
        out.foot[k] = foot;
      ++foot;
    }
    if (out.foot[k] < 0) return false;
  }
  return true;
}

// The paper person's shoes (ergolift-human's frames).
inline constexpr std::array<std::string_view, msg::kShoeWrenches> kDefaultShoeFrames{
    "l_shoe_front_ft", "l_shoe_rear_ft", "r_shoe_front_ft", "r_shoe_rear_ft"};

template <class S>
HumanInputStatus human_inputs(const msg::HumanState& x, const ShoeFrames& shoes,
                              rbd::Workspace<typename S::Human>& ws, ControllerInputs<S>& in) noexcept {
  using Human = typename S::Human;
  if (x.n_joints != static_cast<std::uint32_t>(Human::n_joints)) return HumanInputStatus::joint_count;
  in.q_human.p_IB = Eigen::Vector3d(x.p_IB[0], x.p_IB[1], x.p_IB[2]);
  in.q_human.R_IB = Eigen::Quaterniond(x.quat_IB[0], x.quat_IB[1], x.quat_IB[2], x.quat_IB[3]).normalized().toRotationMatrix();
  for (int i = 0; i < 3; ++i) {
    in.nu_human(i) = x.v_IB[static_cast<std::size_t>(i)];
    in.nu_human(3 + i) = x.omega_IB[static_cast<std::size_t>(i)];
  }
  for (int j = 0; j < Human::n_joints; ++j) {
    in.q_human.s(j) = x.s[static_cast<std::size_t>(j)];
    in.nu_human(6 + j) = x.s_dot[static_cast<std::size_t>(j)];
  }
  in.human_timestamp = static_cast<double>(x.source_stamp_ns) * 1e-9;
  if ((x.flags & msg::kShoesValid) == 0) return HumanInputStatus::no_shoes;
  for (int i = 0; i < 6; ++i) in.human_momentum_rate(i) = x.momentum_rate_G[static_cast<std::size_t>(i)];
  rbd::forward_kinematics<Human>(in.q_human, ws);
  std::array<int, 4> sole{-1, -1, -1, -1};
  int foot = 0;
  for (const auto& c : S::contacts)
    if (c.agent == Agent::human && c.kind == ContactKind::foot && foot < 4) sole[static_cast<std::size_t>(foot++)] = c.frame;
  in.shoe_wrenches.setZero();
  for (int k = 0; k < msg::kShoeWrenches; ++k) {
    const auto& w = x.shoe_wrench[static_cast<std::size_t>(k)];
    const Eigen::Vector3d f(w[0], w[1], w[2]), tau(w[3], w[4], w[5]);
    const int slot = shoes.foot[static_cast<std::size_t>(k)];
    const Eigen::Vector3d r = rbd::frame_position<Human>(ws, shoes.frame[static_cast<std::size_t>(k)]) -
                              rbd::frame_position<Human>(ws, sole[static_cast<std::size_t>(slot)]);
    in.shoe_wrenches.template segment<3>(6 * slot) += f;
    in.shoe_wrenches.template segment<3>(6 * slot + 3) += tau + r.cross(f);
  }
  return HumanInputStatus::ok;
}

}  // namespace ergolift::control
