#pragma once
// `ergolift sim --realtime --human state|suit`: the simulated person over DDS for the robot
// computer on its own clock, at the person's rate (SimOptions::human_rate), for a generated
// scenario S.
//   state  the person's true state as `ergolift stream` publishes it (msg::HumanState on
//          rt/ergolift/human_state): an ideal suit and estimator, for comparisons;
//   suit   what the suit and the shoes would measure on the person
//          (perception::SuitMeasurement: each IMU's orientation, angular velocity and
//          specific force, each shoe's force-torque sensors), as ROS 2 sensor_msgs/Imu and
//          geometry_msgs/WrenchStamped (stream::SuitPublisher), for `ergolift stream
//          --input dds` to estimate the state from.
// Stamps run on while the world is held at its start, as a suit's clock would.
// The simulator's world frame is the suit's: the robot computer registers the two at the
// grasp (estimation::OwnEstimates).
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "ergolift/control/human_inputs.hpp"
#include "ergolift/msg/human_state.hpp"
#include "ergolift/rbd/center_of_mass.hpp"
#include "ergolift/sim/person_driver.hpp"
#include "ergolift/perception/suit_layout.hpp"
#include "ergolift/perception/suit_measurement.hpp"
#include "ergolift/stream/human_state_publisher.hpp"
#include "ergolift/stream/suit_publisher.hpp"

namespace ergolift::sim {

// The person's state as the stream's message: the shoe wrenches put the whole foot wrench
// on each foot's front force-torque frame (so that control::human_inputs, which sums a
// foot's shoes back to its sole, gives the foot's wrench exactly).
template <class S>
msg::HumanState human_state_message(const typename PersonDriver<S>::Tick& person, const control::ShoeFrames& shoes,
                                    rbd::Workspace<typename S::Human>& ws, double t) {
  using Human = typename S::Human;
  msg::HumanState x;
  x.source_stamp_ns = std::llround(t * 1e9);
  x.n_joints = Human::n_joints;
  const auto& q = person.state.q;
  const auto& nu = person.state.nu;
  for (int i = 0; i < 3; ++i) {
    x.p_IB[static_cast<std::size_t>(i)] = q.p_IB(i);
    x.v_IB[static_cast<std::size_t>(i)] = nu(i);
    x.omega_IB[static_cast<std::size_t>(i)] = nu(3 + i);
    x.momentum_rate_G[static_cast<std::size_t>(i)] = person.momentum_rate(i);
    x.momentum_rate_G[static_cast<std::size_t>(3 + i)] = person.momentum_rate(3 + i);
  }
  const Eigen::Quaterniond quat(q.R_IB);
  x.quat_IB = {quat.w(), quat.x(), quat.y(), quat.z()};
  for (int j = 0; j < Human::n_joints; ++j) {
    x.s[static_cast<std::size_t>(j)] = q.s(j);
    x.s_dot[static_cast<std::size_t>(j)] = nu(6 + j);
  }
  rbd::forward_kinematics<Human>(q, ws);
  const Eigen::Vector3d p_IG = rbd::center_of_mass<Human>(ws);
  for (int i = 0; i < 3; ++i) x.p_IG[static_cast<std::size_t>(i)] = p_IG(i);
  // The person's foot contacts in S::contacts order, as the message's slots see them.
  int sole[4] = {-1, -1, -1, -1}, foot = 0;
  for (const auto& c : S::contacts)
    if (c.agent == control::Agent::human && c.kind == control::ContactKind::foot && foot < 4) sole[foot++] = c.frame;
  for (int k = 0; k < msg::kShoeWrenches; k += 2) {  // each foot's front shoe sensor
    const int slot = shoes.foot[static_cast<std::size_t>(k)];
    const Eigen::Vector3d f = person.w_feet.template segment<3>(6 * slot);
    const Eigen::Vector3d tau_sole = person.w_feet.template segment<3>(6 * slot + 3);
    const Eigen::Vector3d r = rbd::frame_position<Human>(ws, shoes.frame[static_cast<std::size_t>(k)]) -
                              rbd::frame_position<Human>(ws, sole[slot]);
    const Eigen::Vector3d tau = tau_sole - r.cross(f);
    auto& w = x.shoe_wrench[static_cast<std::size_t>(k)];
    for (int i = 0; i < 3; ++i) {
      w[static_cast<std::size_t>(i)] = f(i);
      w[static_cast<std::size_t>(3 + i)] = tau(i);
    }
    if (f.z() > 50.0) x.flags |= slot == 0 ? msg::kLeftFootContact : msg::kRightFootContact;
  }
  x.flags |= msg::kShoesValid;
  return x;
}

template <class S>
class PersonBroadcast {
 public:
  using Human = typename S::Human;

  // `mode`: state or suit. Throws std::runtime_error (DDS) or std::invalid_argument (the
  // person has no shoe or sensor frames).
  PersonBroadcast(const std::string& mode, double rate_hz, double dt)
      : period_s_(1.0 / rate_hz), dt_(dt), every_(std::max(1L, std::lround(1.0 / (rate_hz * dt)))) {
    if (mode != "state" && mode != "suit") throw std::invalid_argument("--human: '" + mode + "' is none, state or suit");
    ws_ = std::make_unique<rbd::Workspace<Human>>();
    if (mode == "suit") {
      suit_ = std::make_unique<perception::SuitMeasurement<Human>>(perception::imu_frames<Human>(),
                                                                   perception::default_shoe_channels());
      suit_publisher_ = std::make_unique<stream::SuitPublisher>(suit_->header());
      const int l = rbd::frame_index<Human>("l_sole"), r = rbd::frame_index<Human>("r_sole");
      int foot = 0;
      for (const auto& c : S::contacts) {
        if (c.agent != control::Agent::human || c.kind != control::ContactKind::foot) continue;
        if (c.frame == l) left_foot_ = foot;
        if (c.frame == r) right_foot_ = foot;
        ++foot;
      }
      if (left_foot_ < 0 || right_foot_ < 0)
        throw std::invalid_argument("--human suit: the scenario's person has no foot contacts on l_sole and r_sole");
      return;
    }
    if (!control::find_shoe_frames<S>(control::kDefaultShoeFrames, shoes_))
      throw std::invalid_argument("--human state: the scenario's person has no shoe force-torque frames");
    stream::PublisherOptions options;
    options.period_s = period_s_;
    options.ros_topics = false;
    for (const auto& n : Human::joint_names) options.joint_names.emplace_back(n);
    publisher_ = std::make_unique<stream::HumanStatePublisher>(options);
  }

  // Called every period of the world, the person at simulated time t (`held`: the world
  // is held at its start); publishes every rate's period. Returns false when a write failed.
  bool offer(const typename PersonDriver<S>::Tick& person, double t, bool held = false) {
    if (held) held_s_ += dt_;
    if (calls_++ % every_ != 0) return true;
    const double stamp = held_s_ + t;
    bool ok = false;
    if (suit_) {
      const auto& w = person.w_feet;
      const perception::RecordingFrame frame =
          suit_->measure(stamp, person.state.q, person.state.nu, person.nu_dot, w.template segment<6>(6 * left_foot_),
                         w.template segment<6>(6 * right_foot_));
      ok = suit_publisher_->publish(frame);
    } else {
      msg::HumanState x = human_state_message<S>(person, shoes_, *ws_, stamp);
      x.sequence_number = published_ + 1;
      ok = publisher_->publish(x);
    }
    ++published_;
    failures_ += !ok;
    return ok;
  }

  [[nodiscard]] std::uint64_t published() const noexcept { return published_; }
  [[nodiscard]] std::uint64_t failures() const noexcept { return failures_; }

 private:
  double period_s_, dt_;
  double held_s_ = 0.0;  // time the world was held
  control::ShoeFrames shoes_;
  std::unique_ptr<perception::SuitMeasurement<Human>> suit_;
  std::unique_ptr<stream::SuitPublisher> suit_publisher_;
  int left_foot_ = -1, right_foot_ = -1;  // among the person's foot contacts
  std::unique_ptr<stream::HumanStatePublisher> publisher_;
  std::unique_ptr<rbd::Workspace<Human>> ws_;
  long every_;  // periods of the world per sample
  long calls_ = 0;
  std::uint64_t published_ = 0, failures_ = 0;
};

}  // namespace ergolift::sim
