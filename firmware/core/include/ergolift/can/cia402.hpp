#pragma once
// CiA 402 (IEC 61800-7-201) drive state machine: statusword decoding, controlword
// commands, the drive's transitions and the master's choice of the next command.
// Table references are to the power drive system state machine of CiA 402-2.

#include <cstdint>

namespace ergolift::can::cia402 {

// Object dictionary indices used by the cyclic synchronous torque profile.
namespace object {
inline constexpr std::uint16_t controlword = 0x6040;
inline constexpr std::uint16_t statusword = 0x6041;
inline constexpr std::uint16_t modes_of_operation = 0x6060;
inline constexpr std::uint16_t modes_of_operation_display = 0x6061;
inline constexpr std::uint16_t position_actual = 0x6064;
inline constexpr std::uint16_t velocity_actual = 0x606C;
inline constexpr std::uint16_t target_torque = 0x6071;
inline constexpr std::uint16_t motor_rated_torque = 0x6076;
inline constexpr std::uint16_t torque_actual = 0x6077;
}  // namespace object

// Modes of operation (0x6060) used here.
inline constexpr std::int8_t kCyclicSynchronousTorque = 10;

// The states of the power drive system. Values are part of the interface: never renumber.
enum class State : std::uint8_t {
  not_ready_to_switch_on = 0,
  switch_on_disabled = 1,
  ready_to_switch_on = 2,
  switched_on = 3,
  operation_enabled = 4,
  quick_stop_active = 5,
  fault_reaction_active = 6,
  fault = 7,
  unknown = 8,  // a statusword that matches no row of the table
};

constexpr const char* to_string(State s) noexcept {
  switch (s) {
    case State::not_ready_to_switch_on: return "not ready to switch on";
    case State::switch_on_disabled: return "switch on disabled";
    case State::ready_to_switch_on: return "ready to switch on";
    case State::switched_on: return "switched on";
    case State::operation_enabled: return "operation enabled";
    case State::quick_stop_active: return "quick stop active";
    case State::fault_reaction_active: return "fault reaction active";
    case State::fault: return "fault";
    case State::unknown: return "unknown";
  }
  return "unknown";
}

// Statusword bits.
namespace status_bit {
inline constexpr std::uint16_t ready_to_switch_on = 0x0001;
inline constexpr std::uint16_t switched_on = 0x0002;
inline constexpr std::uint16_t operation_enabled = 0x0004;
inline constexpr std::uint16_t fault = 0x0008;
inline constexpr std::uint16_t voltage_enabled = 0x0010;
inline constexpr std::uint16_t quick_stop = 0x0020;  // 0 = quick stop active
inline constexpr std::uint16_t switch_on_disabled = 0x0040;
inline constexpr std::uint16_t warning = 0x0080;
inline constexpr std::uint16_t remote = 0x0200;
inline constexpr std::uint16_t target_reached = 0x0400;
inline constexpr std::uint16_t internal_limit_active = 0x0800;
inline constexpr std::uint16_t drive_follows_command = 0x1000;  // cyclic modes, bit 12
}  // namespace status_bit

// Statusword table: state from bits 6, 5, 3, 2, 1, 0.
constexpr State state_of_statusword(std::uint16_t sw) noexcept {
  if ((sw & 0x004F) == 0x0000) return State::not_ready_to_switch_on;
  if ((sw & 0x004F) == 0x0040) return State::switch_on_disabled;
  if ((sw & 0x006F) == 0x0021) return State::ready_to_switch_on;
  if ((sw & 0x006F) == 0x0023) return State::switched_on;
  if ((sw & 0x006F) == 0x0027) return State::operation_enabled;
  if ((sw & 0x006F) == 0x0007) return State::quick_stop_active;
  if ((sw & 0x004F) == 0x000F) return State::fault_reaction_active;
  if ((sw & 0x004F) == 0x0008) return State::fault;
  return State::unknown;
}

// The state bits a drive reports in each state (bits 0-3, 5, 6; voltage enabled when the
// power stage has voltage).
constexpr std::uint16_t statusword_of_state(State s) noexcept {
  switch (s) {
    case State::not_ready_to_switch_on: return 0x0000;
    case State::switch_on_disabled: return 0x0040;
    case State::ready_to_switch_on: return 0x0031;
    case State::switched_on: return 0x0033;
    case State::operation_enabled: return 0x0037;
    case State::quick_stop_active: return 0x0017;
    case State::fault_reaction_active: return 0x001F;
    case State::fault: return 0x0008;
    case State::unknown: return 0x0000;
  }
  return 0x0000;
}

// Controlword commands (bits 7, 3, 2, 1, 0). Values are the controlwords the master sends.
namespace controlword {
inline constexpr std::uint16_t shutdown = 0x0006;
inline constexpr std::uint16_t switch_on = 0x0007;
inline constexpr std::uint16_t disable_voltage = 0x0000;
inline constexpr std::uint16_t quick_stop = 0x0002;
inline constexpr std::uint16_t disable_operation = 0x0007;
inline constexpr std::uint16_t enable_operation = 0x000F;
inline constexpr std::uint16_t fault_reset = 0x0080;  // acts on the rising edge of bit 7
}  // namespace controlword

enum class Command : std::uint8_t {
  shutdown = 0,
  switch_on = 1,                // also "disable operation" (same bits)
  switch_on_enable_operation = 2,  // also "enable operation"
  disable_voltage = 3,
  quick_stop = 4,
  fault_reset = 5,
  none = 6,  // bits that match no command
};

// Controlword table. Bit 7 set (with the edge checked by the caller) is fault reset.
constexpr Command command_of_controlword(std::uint16_t cw) noexcept {
  if ((cw & 0x0080) != 0) return Command::fault_reset;
  if ((cw & 0x0082) == 0x0000) return Command::disable_voltage;
  if ((cw & 0x0086) == 0x0002) return Command::quick_stop;
  if ((cw & 0x0087) == 0x0006) return Command::shutdown;
  if ((cw & 0x008F) == 0x0007) return Command::switch_on;
  if ((cw & 0x008F) == 0x000F) return Command::switch_on_enable_operation;
  return Command::none;
}

struct Transition {
  State next = State::not_ready_to_switch_on;
  std::uint8_t number = 0;  // the transition's number in the standard, 0 when none taken
};

// The drive's reaction to a controlword (transitions 2-12, 15, 16). `previous_cw` is the
// last controlword received, for the fault-reset edge. Transitions 0, 1 (power-up and
// self-test), 13 (a fault) and 14 (fault reaction done) are the drive's own events.
constexpr Transition drive_transition(State s, std::uint16_t cw,
                                      std::uint16_t previous_cw) noexcept {
  const Command c = command_of_controlword(cw);
  const bool reset_edge = (cw & 0x0080) != 0 && (previous_cw & 0x0080) == 0;
  switch (s) {
    case State::switch_on_disabled:
      if (c == Command::shutdown) return {State::ready_to_switch_on, 2};
      break;
    case State::ready_to_switch_on:
      if (c == Command::switch_on || c == Command::switch_on_enable_operation)
        return {State::switched_on, 3};
      if (c == Command::disable_voltage || c == Command::quick_stop)
        return {State::switch_on_disabled, 7};
      break;
    case State::switched_on:
      if (c == Command::switch_on_enable_operation) return {State::operation_enabled, 4};
      if (c == Command::shutdown) return {State::ready_to_switch_on, 6};
      if (c == Command::disable_voltage || c == Command::quick_stop)
        return {State::switch_on_disabled, 10};
      break;
    case State::operation_enabled:
      if (c == Command::switch_on) return {State::switched_on, 5};
      if (c == Command::shutdown) return {State::ready_to_switch_on, 8};
      if (c == Command::disable_voltage) return {State::switch_on_disabled, 9};
      if (c == Command::quick_stop) return {State::quick_stop_active, 11};
      break;
    case State::quick_stop_active:
      if (c == Command::disable_voltage) return {State::switch_on_disabled, 12};
      if (c == Command::switch_on_enable_operation) return {State::operation_enabled, 16};
      break;
    case State::fault:
      if (c == Command::fault_reset && reset_edge) return {State::switch_on_disabled, 15};
      break;
    case State::not_ready_to_switch_on:
    case State::fault_reaction_active:
    case State::unknown:
      break;
  }
  return {s, 0};
}

// The controlword a master sends to move a drive in state `s` one step towards
// operation enabled (enable) or switch on disabled (!enable). `fault_reset` asks for a
// reset when in fault: the master alternates 0x0080 and 0x0000 to make the edge.
constexpr std::uint16_t master_controlword(State s, bool enable, bool fault_reset,
                                           std::uint16_t previous_cw) noexcept {
  if (!enable) {
    if (s == State::fault && fault_reset)
      return (previous_cw & 0x0080) != 0 ? controlword::disable_voltage : controlword::fault_reset;
    return controlword::disable_voltage;
  }
  switch (s) {
    case State::switch_on_disabled: return controlword::shutdown;
    case State::ready_to_switch_on: return controlword::switch_on;
    case State::switched_on: return controlword::enable_operation;
    case State::operation_enabled: return controlword::enable_operation;
    case State::quick_stop_active: return controlword::disable_voltage;
    case State::fault:
      if (fault_reset)
        return (previous_cw & 0x0080) != 0 ? controlword::disable_voltage
                                           : controlword::fault_reset;
      return controlword::disable_voltage;
    case State::not_ready_to_switch_on:
    case State::fault_reaction_active:
    case State::unknown:
      return controlword::disable_voltage;
  }
  return controlword::disable_voltage;
}

}  // namespace ergolift::can::cia402
