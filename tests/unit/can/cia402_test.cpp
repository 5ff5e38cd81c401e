// The CiA 402 state machine against the tables of the standard (CiA 402-2 / IEC 61800-7-201):
// statusword decoding, controlword commands, every numbered transition, and the master's
// enable and disable sequences.
#include <gtest/gtest.h>

#include "ergolift/can/cia402.hpp"

namespace {

using namespace ergolift::can::cia402;

TEST(Cia402Statusword, DecodesEveryRowOfTheTable) {
  // Statusword patterns (x = don't care), bits 6 5 3 2 1 0.
  struct Row {
    std::uint16_t mask, value;
    State state;
  };
  const Row rows[] = {
      {0x004F, 0x0000, State::not_ready_to_switch_on},  // x0xx 0000
      {0x004F, 0x0040, State::switch_on_disabled},      // x1xx 0000
      {0x006F, 0x0021, State::ready_to_switch_on},      // x01x 0001
      {0x006F, 0x0023, State::switched_on},             // x01x 0011
      {0x006F, 0x0027, State::operation_enabled},       // x01x 0111
      {0x006F, 0x0007, State::quick_stop_active},       // x00x 0111
      {0x004F, 0x000F, State::fault_reaction_active},   // x0xx 1111
      {0x004F, 0x0008, State::fault},                   // x0xx 1000
  };
  // Every statusword that matches a row decodes to that row's state, whatever the
  // don't-care bits; every other one is unknown.
  for (std::uint32_t sw = 0; sw <= 0xFFFF; ++sw) {
    State expected = State::unknown;
    for (const Row& r : rows)
      if ((sw & r.mask) == r.value) expected = r.state;
    ASSERT_EQ(state_of_statusword(static_cast<std::uint16_t>(sw)), expected) << std::hex << sw;
  }
}

TEST(Cia402Statusword, StateBitsRoundTrip) {
  for (int s = 0; s <= static_cast<int>(State::fault); ++s) {
    const auto state = static_cast<State>(s);
    EXPECT_EQ(state_of_statusword(statusword_of_state(state)), state) << to_string(state);
    // Extra bits the drive may set (remote, warning, bit 12) do not change the state.
    EXPECT_EQ(state_of_statusword(statusword_of_state(state) | 0x1280), state);
  }
}

TEST(Cia402Controlword, DecodesTheCommandTable) {
  // Commands by bits 7 3 2 1 0 (x = don't care).
  EXPECT_EQ(command_of_controlword(0x0006), Command::shutdown);        // 0 x 1 1 0
  EXPECT_EQ(command_of_controlword(0x000E), Command::shutdown);
  EXPECT_EQ(command_of_controlword(0x0007), Command::switch_on);       // 0 0 1 1 1
  EXPECT_EQ(command_of_controlword(0x000F), Command::switch_on_enable_operation);  // 0 1 1 1 1
  EXPECT_EQ(command_of_controlword(0x0000), Command::disable_voltage);  // 0 x x 0 x
  EXPECT_EQ(command_of_controlword(0x000D), Command::disable_voltage);
  EXPECT_EQ(command_of_controlword(0x0002), Command::quick_stop);       // 0 x 0 1 x
  EXPECT_EQ(command_of_controlword(0x000B), Command::quick_stop);
  EXPECT_EQ(command_of_controlword(0x0080), Command::fault_reset);      // edge of bit 7
  // Bits above 7 (halt, manufacturer bits) do not change the command.
  EXPECT_EQ(command_of_controlword(0x010F), Command::switch_on_enable_operation);
  EXPECT_EQ(controlword::shutdown, 0x0006);
  EXPECT_EQ(controlword::switch_on, 0x0007);
  EXPECT_EQ(controlword::enable_operation, 0x000F);
  EXPECT_EQ(controlword::disable_voltage, 0x0000);
  EXPECT_EQ(controlword::quick_stop, 0x0002);
  EXPECT_EQ(controlword::fault_reset, 0x0080);
}

TEST(Cia402Transitions, EveryNumberedTransitionOfTheTable) {
  struct Row {
    int number;
    State from;
    std::uint16_t cw;
    State to;
  };
  const Row rows[] = {
      {2, State::switch_on_disabled, controlword::shutdown, State::ready_to_switch_on},
      {3, State::ready_to_switch_on, controlword::switch_on, State::switched_on},
      {3, State::ready_to_switch_on, controlword::enable_operation, State::switched_on},
      {4, State::switched_on, controlword::enable_operation, State::operation_enabled},
      {5, State::operation_enabled, controlword::disable_operation, State::switched_on},
      {6, State::switched_on, controlword::shutdown, State::ready_to_switch_on},
      {7, State::ready_to_switch_on, controlword::disable_voltage, State::switch_on_disabled},
      {7, State::ready_to_switch_on, controlword::quick_stop, State::switch_on_disabled},
      {8, State::operation_enabled, controlword::shutdown, State::ready_to_switch_on},
      {9, State::operation_enabled, controlword::disable_voltage, State::switch_on_disabled},
      {10, State::switched_on, controlword::disable_voltage, State::switch_on_disabled},
      {10, State::switched_on, controlword::quick_stop, State::switch_on_disabled},
      {11, State::operation_enabled, controlword::quick_stop, State::quick_stop_active},
      {12, State::quick_stop_active, controlword::disable_voltage, State::switch_on_disabled},
      {15, State::fault, controlword::fault_reset, State::switch_on_disabled},
      {16, State::quick_stop_active, controlword::enable_operation, State::operation_enabled},
  };
  for (const Row& r : rows) {
    const Transition t = drive_transition(r.from, r.cw, 0x0000);
    EXPECT_EQ(t.next, r.to) << "transition " << r.number;
    EXPECT_EQ(t.number, r.number) << "transition " << r.number;
  }
}

TEST(Cia402Transitions, CommandsThatDoNotApplyLeaveTheState) {
  // Switch on disabled ignores everything but shutdown.
  for (std::uint16_t cw : {controlword::switch_on, controlword::enable_operation,
                           controlword::quick_stop, controlword::disable_voltage})
    EXPECT_EQ(drive_transition(State::switch_on_disabled, cw, 0).number, 0) << cw;
  // Enable operation straight from switch on disabled does nothing (needs 2, 3, 4).
  EXPECT_EQ(drive_transition(State::switch_on_disabled, 0x000F, 0).next,
            State::switch_on_disabled);
  // Fault: only the rising edge of bit 7 resets.
  EXPECT_EQ(drive_transition(State::fault, controlword::fault_reset, 0x0080).number, 0);
  EXPECT_EQ(drive_transition(State::fault, controlword::enable_operation, 0).number, 0);
  // Fault reaction active and not ready to switch on leave on their own events only.
  for (std::uint16_t cw = 0; cw < 0x100; ++cw) {
    EXPECT_EQ(drive_transition(State::fault_reaction_active, cw, 0).number, 0);
    EXPECT_EQ(drive_transition(State::not_ready_to_switch_on, cw, 0).number, 0);
  }
}

// Drives a drive model with the master's controlwords until it stops moving.
State walk(State s, bool enable, bool reset, int steps, int& taken) {
  std::uint16_t previous = 0;
  taken = 0;
  for (int i = 0; i < steps; ++i) {
    const std::uint16_t cw = master_controlword(s, enable, reset, previous);
    const Transition t = drive_transition(s, cw, previous);
    previous = cw;
    if (t.number != 0) ++taken;
    s = t.next;
  }
  return s;
}

TEST(Cia402Master, EnablesFromEveryStateAndDisables) {
  int taken = 0;
  EXPECT_EQ(walk(State::switch_on_disabled, true, false, 10, taken), State::operation_enabled);
  EXPECT_EQ(taken, 3);  // transitions 2, 3, 4
  EXPECT_EQ(walk(State::ready_to_switch_on, true, false, 10, taken), State::operation_enabled);
  EXPECT_EQ(walk(State::switched_on, true, false, 10, taken), State::operation_enabled);
  EXPECT_EQ(walk(State::quick_stop_active, true, false, 10, taken), State::operation_enabled);
  EXPECT_EQ(walk(State::fault, true, true, 10, taken), State::operation_enabled);
  EXPECT_EQ(taken, 4);  // 15, 2, 3, 4
  // Without a reset request a drive in fault stays in fault.
  EXPECT_EQ(walk(State::fault, true, false, 10, taken), State::fault);
  EXPECT_EQ(walk(State::operation_enabled, false, false, 10, taken), State::switch_on_disabled);
  EXPECT_EQ(taken, 1);  // 9
}

}  // namespace
