#include "ergolift/sim/simulated_drive.hpp"

namespace ergolift::sim {

namespace canopen = can::canopen;
namespace cia402 = can::cia402;
namespace pdo = can::pdo;

SimulatedDrive::SimulatedDrive(const SimulatedDriveSettings& settings) : settings_(settings) {}

std::uint16_t SimulatedDrive::statusword() const {
  std::uint16_t sw = cia402::statusword_of_state(state_) | cia402::status_bit::remote;
  if (state_ == cia402::State::operation_enabled && mode_ == cia402::kCyclicSynchronousTorque)
    sw |= cia402::status_bit::drive_follows_command;
  return sw;
}

double SimulatedDrive::commanded_torque() const {
  if (holding_ && state_ == cia402::State::quick_stop_active) {
    const double rated = settings_.scaling.gear_ratio * settings_.scaling.rated_torque;
    const double tau = -rated * (settings_.hold_stiffness * (position_ - held_position_) +
                                 settings_.hold_damping * velocity_);
    const double max = settings_.hold_max * rated;
    return tau > max ? max : tau < -max ? -max : tau;
  }
  if (state_ != cia402::State::operation_enabled || mode_ != cia402::kCyclicSynchronousTorque)
    return 0.0;
  return settings_.scaling.torque(target_torque_);
}

void SimulatedDrive::set_joint_state(double position, double velocity, double measured_torque) {
  position_ = position;
  velocity_ = velocity;
  measured_torque_ = measured_torque;
}

void SimulatedDrive::send(can::Frame frame, std::int64_t now_ns, Frames& out) const {
  if (silent_) return;
  frame.bus = settings_.bus;
  frame.timestamp_ns = now_ns;
  out.push_back(frame);
}

void SimulatedDrive::power_on(std::int64_t now_ns, Frames& out) {
  powered_ = true;
  state_ = cia402::State::not_ready_to_switch_on;  // transition 0
  state_ = cia402::State::switch_on_disabled;      // transition 1 (self-test passed)
  last_transition_ = 1;
  controlword_ = 0;
  target_torque_ = 0;
  mode_ = 0;
  pending_valid_ = false;
  error_code_ = 0;
  last_sync_ns_ = -1;
  holding_ = false;
  send(canopen::heartbeat_frame(settings_.node, canopen::NmtState::boot_up), now_ns, out);
  nmt_ = canopen::NmtState::pre_operational;
  last_heartbeat_ns_ = now_ns;
}

void SimulatedDrive::tick(std::int64_t now_ns, Frames& out) {
  if (!powered_) return;
  if (state_ == cia402::State::fault_reaction_active) {
    state_ = cia402::State::fault;  // transition 14: the reaction (torque off) is done
    last_transition_ = 14;
  }
  if (settings_.sync_timeout_ns > 0 && last_sync_ns_ >= 0 && !holding_ &&
      state_ == cia402::State::operation_enabled && mode_ == cia402::kCyclicSynchronousTorque &&
      now_ns - last_sync_ns_ > settings_.sync_timeout_ns) {
    state_ = cia402::State::quick_stop_active;  // transition 11, by the drive itself
    last_transition_ = 11;
    holding_ = true;
    held_position_ = position_;
    error_code_ = 0x8100;  // communication, generic
    canopen::Emergency e;
    e.error_code = error_code_;
    e.error_register = 0x11;  // generic and communication error
    send(canopen::emcy_frame(settings_.node, e), now_ns, out);
  }
  if (heartbeat_enabled_ && now_ns - last_heartbeat_ns_ >= settings_.heartbeat_period_ns) {
    last_heartbeat_ns_ = now_ns;
    send(canopen::heartbeat_frame(settings_.node, nmt_), now_ns, out);
  }
}

void SimulatedDrive::inject_fault(std::uint16_t error_code, std::int64_t now_ns, Frames& out) {
  if (!powered_) return;
  state_ = cia402::State::fault_reaction_active;  // transition 13
  last_transition_ = 13;
  error_code_ = error_code;
  canopen::Emergency e;
  e.error_code = error_code;
  e.error_register = 0x01;  // generic error
  if (nmt_ != canopen::NmtState::stopped) send(canopen::emcy_frame(settings_.node, e), now_ns, out);
}

void SimulatedDrive::apply_command(std::int64_t now_ns, Frames& out) {
  if (!pending_valid_) return;
  pending_valid_ = false;
  const std::uint16_t previous = controlword_;
  controlword_ = pending_.controlword;
  target_torque_ = pending_.target_torque;
  mode_ = pending_.mode;
  const cia402::Transition t = cia402::drive_transition(state_, controlword_, previous);
  if (t.number != 0) {
    state_ = t.next;
    last_transition_ = t.number;
    if (state_ != cia402::State::quick_stop_active) holding_ = false;
    if (t.number == 15 && error_code_ != 0) {
      error_code_ = 0;
      send(canopen::emcy_frame(settings_.node, canopen::Emergency{}), now_ns, out);  // reset
    }
  }
}

void SimulatedDrive::send_feedback(std::int64_t now_ns, Frames& out) {
  if (!feedback_enabled_) return;
  pdo::Feedback fb;
  fb.statusword = statusword();
  fb.position = settings_.scaling.position_counts(position_);
  fb.velocity = settings_.scaling.velocity_counts(velocity_);
  fb.torque = settings_.scaling.torque_command(measured_torque_);
  fb.mode_display = mode_;
  can::Frame frames[2];
  const std::size_t n = pdo::encode_feedback(settings_.kind, settings_.node, fb, frames);
  if (tpdo1_length_override_ != 0) frames[0].length = tpdo1_length_override_;
  for (std::size_t i = 0; i < n; ++i) send(frames[i], now_ns, out);
}

void SimulatedDrive::on_frame(const can::Frame& f, std::int64_t now_ns, Frames& out) {
  if (!powered_ || f.bus != settings_.bus || f.is_error() || f.is_extended() || f.is_remote())
    return;
  if (f.id == canopen::kNmtCobId) {
    if (f.length != 2 || (f.data[1] != 0 && f.data[1] != settings_.node)) return;
    switch (static_cast<canopen::NmtCommand>(f.data[0])) {
      case canopen::NmtCommand::start: nmt_ = canopen::NmtState::operational; break;
      case canopen::NmtCommand::stop: nmt_ = canopen::NmtState::stopped; break;
      case canopen::NmtCommand::enter_pre_operational:
        nmt_ = canopen::NmtState::pre_operational;
        break;
      case canopen::NmtCommand::reset_node: power_on(now_ns, out); break;
      case canopen::NmtCommand::reset_communication:
        send(canopen::heartbeat_frame(settings_.node, canopen::NmtState::boot_up), now_ns, out);
        nmt_ = canopen::NmtState::pre_operational;
        break;
    }
    return;
  }
  if (f.id == canopen::kSyncCobId && f.length <= 1) {
    if (nmt_ != canopen::NmtState::operational) return;
    ++syncs_;
    last_sync_ns_ = now_ns;
    apply_command(now_ns, out);
    send_feedback(now_ns, out);
    return;
  }
  if (nmt_ != canopen::NmtState::operational) return;  // PDOs only when operational
  if (settings_.packed_commands) {
    const std::size_t end = (settings_.packed_slot + 1u) * pdo::kCommandBytes;
    if (f.id == settings_.packed_cob_id && f.is_fd() && f.length >= end) {
      pending_ = pdo::get_command(&f.data[settings_.packed_slot * pdo::kCommandBytes]);
      pending_valid_ = true;
    }
    return;
  }
  if (f.id == canopen::kRpdo1Base + settings_.node && f.length == pdo::kCommandBytes) {
    pending_ = pdo::get_command(&f.data[0]);
    pending_valid_ = true;
  }
}

SimulatedDrive& SimulatedDriveGroup::add(const SimulatedDriveSettings& settings) {
  drives_.emplace_back(settings);
  return drives_.back();
}
void SimulatedDriveGroup::power_on(std::int64_t now_ns, SimulatedDrive::Frames& out) {
  for (auto& d : drives_) d.power_on(now_ns, out);
}
void SimulatedDriveGroup::on_frame(const can::Frame& frame, std::int64_t now_ns,
                                   SimulatedDrive::Frames& out) {
  for (auto& d : drives_) d.on_frame(frame, now_ns, out);
}
void SimulatedDriveGroup::tick(std::int64_t now_ns, SimulatedDrive::Frames& out) {
  for (auto& d : drives_) d.tick(now_ns, out);
}

}  // namespace ergolift::sim
