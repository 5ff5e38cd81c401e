#pragma once
// A simulated CiA 402 drive in cyclic synchronous torque mode, as a CANopen slave.
//
// It boots (boot-up message, NMT pre-operational, CiA 402 switch on disabled), obeys NMT,
// takes its command RPDO (its own RPDO1, or its slot of a packed CAN FD frame), latches
// it on SYNC, steps the CiA 402 state machine with the controlword, and answers every
// SYNC with its TPDOs while operational. It sends heartbeats and emergency messages.
// The joint side (position, velocity, measured torque in SI units) is set by whoever
// simulates the mechanics; commanded_torque() is what the drive applies.
//
// Frames out go to a caller-provided list, so the drive works on any transport.

#include <cstdint>
#include <vector>

#include "ergolift/can/canopen.hpp"
#include "ergolift/can/cia402.hpp"
#include "ergolift/can/frame.hpp"
#include "ergolift/can/pdo.hpp"
#include "ergolift/can/scaling.hpp"

namespace ergolift::sim {

struct SimulatedDriveSettings {
  std::uint8_t node = 1;
  std::uint8_t bus = 0;
  can::pdo::BusKind kind = can::pdo::BusKind::can;
  bool packed_commands = false;  // read the command from slot `packed_slot` of a packed frame
  std::uint32_t packed_cob_id = can::pdo::kDefaultPackedCommandCobId;
  std::uint8_t packed_slot = 0;
  can::JointScaling scaling{};
  std::int64_t heartbeat_period_ns = 50'000'000;
  // The reaction to losing the master, as a drive configured for a robot that must not go
  // limp under load (CiA 402's abort connection option 0x6007 = 3, quick stop, with quick stop
  // option 0x605A = 6, stay in quick stop active): no SYNC for `sync_timeout_ns` while
  // operation enabled, and the drive holds the joint where it is with its own loop,
  // τ = −k (q − q_held) − d q̇ within ±`hold_max`. 0: no watchdog, the latched torque stays.
  // The gains are per newton metre of the joint's rated torque (gear ratio × 0x6076).
  std::int64_t sync_timeout_ns = 50'000'000;
  double hold_stiffness = 20.0;  // N m/rad per N m rated
  double hold_damping = 1.0;     // N m s/rad per N m rated
  double hold_max = 3.0;         // rated torques
};

class SimulatedDrive {
 public:
  using Frames = std::vector<can::Frame>;

  explicit SimulatedDrive(const SimulatedDriveSettings& settings);

  // Power-up: transitions 0 and 1, boot-up message, NMT pre-operational.
  void power_on(std::int64_t now_ns, Frames& out);
  // A frame seen on the drive's bus (frames of other buses are ignored).
  void on_frame(const can::Frame& frame, std::int64_t now_ns, Frames& out);
  // Time passing: heartbeats, the end of a fault reaction, the master's SYNC missed.
  void tick(std::int64_t now_ns, Frames& out);

  // Joint side, SI units.
  void set_joint_state(double position, double velocity, double measured_torque);
  // Joint torque [N m] the drive applies: the latched target while operation enabled in
  // cyclic synchronous torque mode, its holding torque after losing the master, otherwise 0.
  [[nodiscard]] double commanded_torque() const;
  // The drive lost its master and holds its joint (sync_timeout_ns).
  [[nodiscard]] bool holding() const { return holding_; }

  // Fault injection.
  void inject_fault(std::uint16_t error_code, std::int64_t now_ns, Frames& out);  // 13, EMCY
  void set_silent(bool silent) { silent_ = silent; }                 // sends nothing at all
  void set_feedback_enabled(bool enabled) { feedback_enabled_ = enabled; }  // no TPDOs
  void set_heartbeat_enabled(bool enabled) { heartbeat_enabled_ = enabled; }
  void set_tpdo1_length(std::uint8_t length) { tpdo1_length_override_ = length; }  // 0: right

  [[nodiscard]] can::cia402::State state() const { return state_; }
  [[nodiscard]] can::canopen::NmtState nmt() const { return nmt_; }
  [[nodiscard]] std::uint16_t statusword() const;
  [[nodiscard]] std::uint8_t last_transition() const { return last_transition_; }
  [[nodiscard]] std::int8_t mode() const { return mode_; }
  [[nodiscard]] std::uint64_t syncs() const { return syncs_; }
  [[nodiscard]] const SimulatedDriveSettings& settings() const { return settings_; }

 private:
  void send(can::Frame frame, std::int64_t now_ns, Frames& out) const;
  void apply_command(std::int64_t now_ns, Frames& out);
  void send_feedback(std::int64_t now_ns, Frames& out);

  SimulatedDriveSettings settings_;
  can::cia402::State state_ = can::cia402::State::not_ready_to_switch_on;
  can::canopen::NmtState nmt_ = can::canopen::NmtState::unknown;
  can::pdo::Command pending_{};   // received, not yet latched
  bool pending_valid_ = false;
  std::uint16_t controlword_ = 0;  // latched
  std::int16_t target_torque_ = 0;
  std::int8_t mode_ = 0;
  std::uint8_t last_transition_ = 0;
  std::int64_t last_heartbeat_ns_ = 0;
  std::int64_t last_sync_ns_ = -1;  // none yet
  bool holding_ = false;
  double held_position_ = 0.0;
  bool powered_ = false;
  bool silent_ = false;
  bool feedback_enabled_ = true;
  bool heartbeat_enabled_ = true;
  std::uint8_t tpdo1_length_override_ = 0;
  std::uint16_t error_code_ = 0;
  std::uint64_t syncs_ = 0;
  double position_ = 0.0;
  double velocity_ = 0.0;
  double measured_torque_ = 0.0;
};

// The drives of one or more buses behind one frame entry point.
class SimulatedDriveGroup {
 public:
  SimulatedDrive& add(const SimulatedDriveSettings& settings);
  void power_on(std::int64_t now_ns, SimulatedDrive::Frames& out);
  void on_frame(const can::Frame& frame, std::int64_t now_ns, SimulatedDrive::Frames& out);
  void tick(std::int64_t now_ns, SimulatedDrive::Frames& out);
  [[nodiscard]] std::vector<SimulatedDrive>& drives() { return drives_; }
  [[nodiscard]] const std::vector<SimulatedDrive>& drives() const { return drives_; }

 private:
  std::vector<SimulatedDrive> drives_;
};

}  // namespace ergolift::sim
