#include "ergolift/sim/simulated_drives.hpp"

#include <stdexcept>

namespace ergolift::sim {

SimulatedDrives::SimulatedDrives(const platform::DrivesConfig& config, const std::vector<std::string>& joints,
                                 std::int64_t sync_timeout_ns) {
  platform::DrivesConfig ordered;
  std::string error;
  if (!platform::order_drives(config, joints, ordered, error)) throw std::invalid_argument(error);
  std::vector<std::uint8_t> slot(ordered.buses.size(), 0);
  for (const auto& d : ordered.joints) {
    SimulatedDriveSettings s;
    s.node = d.node;
    s.bus = static_cast<std::uint8_t>(d.bus);
    s.kind = ordered.buses[d.bus].kind;
    s.packed_commands = ordered.buses[d.bus].pack_commands;
    s.packed_cob_id = ordered.buses[d.bus].packed_cob_id;
    s.packed_slot = slot[d.bus]++;
    s.scaling = d.scaling;
    s.heartbeat_period_ns = static_cast<std::int64_t>(ordered.heartbeat_period * 1e9);
    s.sync_timeout_ns = sync_timeout_ns;
    group_.add(s);
  }
  measured_torque_.assign(joints.size(), 0.0);
}

std::size_t SimulatedDrives::send_all(platform::Transport& t) {
  std::size_t sent = 0;
  for (const can::Frame& f : frames_) sent += t.send(f) == can::TransportStatus::ok;
  frames_.clear();
  return sent;
}

std::size_t SimulatedDrives::power_on(platform::Transport& t, std::int64_t now_ns) {
  frames_.clear();
  group_.power_on(now_ns, frames_);
  return send_all(t);
}

void SimulatedDrives::set_joints(const Eigen::Ref<const Eigen::VectorXd>& s,
                                 const Eigen::Ref<const Eigen::VectorXd>& s_dot) {
  auto& drives = group_.drives();
  position_.resize(drives.size());
  velocity_.resize(drives.size());
  for (std::size_t j = 0; j < drives.size(); ++j) {
    position_[j] = s(static_cast<Eigen::Index>(j));
    velocity_[j] = s_dot(static_cast<Eigen::Index>(j));
    drives[j].set_joint_state(position_[j], velocity_[j], measured_torque_[j]);
  }
}

void SimulatedDrives::inject_fault(std::size_t j, std::uint16_t error_code, std::int64_t now_ns) {
  group_.drives().at(j).inject_fault(error_code, now_ns, frames_);
}

void SimulatedDrives::offset_position(std::size_t j, double offset) {
  group_.drives().at(j).set_joint_state(position_.at(j) + offset, velocity_.at(j), measured_torque_.at(j));
}

std::size_t SimulatedDrives::take(platform::Transport& t, std::int64_t now_ns) {
  std::size_t n = 0;
  can::Frame f;
  while (t.receive(f) == can::TransportStatus::ok) {
    group_.on_frame(f, now_ns, frames_);
    ++n;
  }
  return n;
}

std::size_t SimulatedDrives::answer(platform::Transport& t, std::int64_t now_ns) {
  group_.tick(now_ns, frames_);
  const std::size_t sent = send_all(t);
  for (std::size_t j = 0; j < measured_torque_.size(); ++j) measured_torque_[j] = applied_torque(j);
  return sent;
}

}  // namespace ergolift::sim
