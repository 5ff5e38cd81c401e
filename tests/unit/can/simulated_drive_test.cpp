// The simulated CiA 402 drive as a CANopen slave, frame by frame.
#include <gtest/gtest.h>

#include "ergolift/sim/simulated_drive.hpp"

namespace {

using namespace ergolift;
namespace canopen = can::canopen;
namespace cia402 = can::cia402;

can::Frame command(std::uint8_t node, std::uint16_t cw, std::int16_t torque) {
  can::Frame f;
  can::pdo::encode_rpdo1(can::pdo::BusKind::can, node, {cw, torque, 10}, f);
  return f;
}

TEST(SimulatedDrive, BootsSendsBootUpAndObeysNmt) {
  sim::SimulatedDriveSettings s;
  s.node = 6;
  sim::SimulatedDrive d(s);
  std::vector<can::Frame> out;
  d.power_on(100, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, 0x706u);
  EXPECT_EQ(out[0].data[0], 0x00);  // boot-up
  EXPECT_EQ(out[0].timestamp_ns, 100);
  EXPECT_EQ(d.nmt(), canopen::NmtState::pre_operational);
  EXPECT_EQ(d.state(), cia402::State::switch_on_disabled);
  out.clear();
  // Pre-operational: SYNC and RPDOs are ignored.
  d.on_frame(command(6, cia402::controlword::shutdown, 0), 200, out);
  d.on_frame(canopen::sync_frame(), 200, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(d.state(), cia402::State::switch_on_disabled);
  // NMT for another node does nothing; for this node (or all) it does.
  d.on_frame(canopen::nmt_frame(canopen::NmtCommand::start, 7), 300, out);
  EXPECT_EQ(d.nmt(), canopen::NmtState::pre_operational);
  d.on_frame(canopen::nmt_frame(canopen::NmtCommand::start, 0), 300, out);
  EXPECT_EQ(d.nmt(), canopen::NmtState::operational);
  d.on_frame(canopen::nmt_frame(canopen::NmtCommand::stop, 6), 300, out);
  EXPECT_EQ(d.nmt(), canopen::NmtState::stopped);
  d.on_frame(canopen::nmt_frame(canopen::NmtCommand::reset_communication, 6), 300, out);
  EXPECT_EQ(d.nmt(), canopen::NmtState::pre_operational);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, 0x706u);
}

TEST(SimulatedDrive, LatchesTheCommandOnSyncAndAnswersWithTpdos) {
  sim::SimulatedDriveSettings s;
  s.node = 2;
  s.scaling = {4096, 10, 1.0, 1.0, 0.0};
  sim::SimulatedDrive d(s);
  std::vector<can::Frame> out;
  d.power_on(0, out);
  d.on_frame(canopen::nmt_frame(canopen::NmtCommand::start, 2), 0, out);
  out.clear();
  d.on_frame(command(2, cia402::controlword::shutdown, 0), 10, out);
  EXPECT_EQ(d.state(), cia402::State::switch_on_disabled);  // not before SYNC
  d.on_frame(canopen::sync_frame(), 20, out);
  EXPECT_EQ(d.state(), cia402::State::ready_to_switch_on);
  EXPECT_EQ(d.last_transition(), 2);
  ASSERT_EQ(out.size(), 2u);  // TPDO1 + TPDO2 on classic CAN
  EXPECT_EQ(out[0].id, 0x182u);
  EXPECT_EQ(cia402::state_of_statusword(can::get_u16(&out[0].data[0])),
            cia402::State::ready_to_switch_on);
  EXPECT_EQ(out[1].id, 0x282u);
  for (std::uint16_t cw : {cia402::controlword::switch_on, cia402::controlword::enable_operation}) {
    d.on_frame(command(2, cw, 500), 30, out);
    d.on_frame(canopen::sync_frame(), 40, out);
  }
  EXPECT_EQ(d.state(), cia402::State::operation_enabled);
  EXPECT_NEAR(d.commanded_torque(), 500 * 10 * 1.0 / 1000.0, 1e-12);  // 5 N m at the joint
  EXPECT_NE(d.statusword() & cia402::status_bit::drive_follows_command, 0);
}

TEST(SimulatedDrive, ReadsItsSlotOfAPackedCanFdCommand) {
  sim::SimulatedDriveSettings s;
  s.node = 9;
  s.kind = can::pdo::BusKind::canfd;
  s.packed_commands = true;
  s.packed_slot = 2;
  sim::SimulatedDrive d(s);
  std::vector<can::Frame> out;
  d.power_on(0, out);
  d.on_frame(canopen::nmt_frame(canopen::NmtCommand::start, 9), 0, out);
  can::Frame packed;
  can::pdo::begin_packed(0x200, 4, packed);
  can::pdo::put_packed(2, {cia402::controlword::shutdown, 0, 10}, packed);
  out.clear();
  d.on_frame(packed, 10, out);
  d.on_frame(canopen::sync_frame(), 20, out);
  EXPECT_EQ(d.state(), cia402::State::ready_to_switch_on);
  ASSERT_EQ(out.size(), 1u);  // one 16-byte TPDO on CAN FD
  EXPECT_EQ(out[0].length, 16);
  EXPECT_TRUE(out[0].is_fd());
}

TEST(SimulatedDrive, FaultSendsEmergencyAndResetClearsIt) {
  sim::SimulatedDriveSettings s;
  s.node = 4;
  sim::SimulatedDrive d(s);
  std::vector<can::Frame> out;
  d.power_on(0, out);
  d.on_frame(canopen::nmt_frame(canopen::NmtCommand::start, 4), 0, out);
  out.clear();
  d.inject_fault(0x3210, 5, out);  // DC link over-voltage
  EXPECT_EQ(d.state(), cia402::State::fault_reaction_active);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, 0x084u);
  EXPECT_EQ(can::get_u16(&out[0].data[0]), 0x3210);
  d.tick(6, out);
  EXPECT_EQ(d.state(), cia402::State::fault);
  EXPECT_EQ(d.last_transition(), 14);
  out.clear();
  d.on_frame(command(4, cia402::controlword::fault_reset, 0), 7, out);
  d.on_frame(canopen::sync_frame(), 8, out);
  EXPECT_EQ(d.state(), cia402::State::switch_on_disabled);
  EXPECT_EQ(d.last_transition(), 15);
  ASSERT_GE(out.size(), 1u);
  EXPECT_EQ(out[0].id, 0x084u);
  EXPECT_EQ(can::get_u16(&out[0].data[0]), 0x0000);  // error reset
}

TEST(SimulatedDrive, HeartbeatEveryPeriod) {
  sim::SimulatedDriveSettings s;
  s.node = 1;
  s.heartbeat_period_ns = 10;
  sim::SimulatedDrive d(s);
  std::vector<can::Frame> out;
  d.power_on(0, out);
  out.clear();
  for (std::int64_t t = 1; t <= 35; ++t) d.tick(t, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].timestamp_ns, 10);
  EXPECT_EQ(out[2].timestamp_ns, 30);
  EXPECT_EQ(out[0].data[0], 0x7F);
  d.set_silent(true);
  out.clear();
  for (std::int64_t t = 36; t <= 100; ++t) d.tick(t, out);
  EXPECT_TRUE(out.empty());
}

// Cut off from its master (no SYNC for sync_timeout_ns while operation enabled), the drive
// quick-stops on its own, says so in an EMCY that may never arrive, and holds its joint where
// it was with its own loop, within hold_max rated torques; the master's disable voltage ends
// the hold. Without the watchdog the latched torque stays.
TEST(SimulatedDrive, LosingTheMastersSyncHoldsTheJointWhereItWas) {
  for (const std::int64_t timeout : {std::int64_t{0}, std::int64_t{50}}) {
    SCOPED_TRACE(timeout);
    sim::SimulatedDriveSettings s;
    s.node = 2;
    s.scaling = {4096, 10, 1.0, 1.0, 0.0};  // 10 N m rated at the joint
    s.sync_timeout_ns = timeout;
    sim::SimulatedDrive d(s);
    std::vector<can::Frame> out;
    d.power_on(0, out);
    d.on_frame(canopen::nmt_frame(canopen::NmtCommand::start, 2), 0, out);
    std::int64_t t = 0;
    for (std::uint16_t cw : {cia402::controlword::shutdown, cia402::controlword::switch_on,
                             cia402::controlword::enable_operation}) {
      d.on_frame(command(2, cw, 500), ++t, out);
      d.on_frame(canopen::sync_frame(), ++t, out);
    }
    ASSERT_EQ(d.state(), cia402::State::operation_enabled);
    d.set_joint_state(0.3, 0.0, 0.0);
    out.clear();
    d.tick(t + 50, out);  // 50 after the last SYNC: not beyond the timeout
    EXPECT_FALSE(d.holding());
    d.tick(t + 51, out);
    if (timeout == 0) {
      EXPECT_FALSE(d.holding());
      EXPECT_EQ(d.state(), cia402::State::operation_enabled);
      EXPECT_NEAR(d.commanded_torque(), 5.0, 1e-12);
      continue;
    }
    ASSERT_TRUE(d.holding());
    EXPECT_EQ(d.state(), cia402::State::quick_stop_active);
    EXPECT_EQ(d.last_transition(), 11);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].id, 0x082u);
    EXPECT_EQ(can::get_u16(&out[0].data[0]), 0x8100);
    EXPECT_NEAR(d.commanded_torque(), 0.0, 1e-12);  // where it was, at rest
    d.set_joint_state(0.35, 0.1, 0.0);
    EXPECT_NEAR(d.commanded_torque(), -10.0 * (20.0 * 0.05 + 1.0 * 0.1), 1e-9);
    d.set_joint_state(1.3, 0.0, 0.0);
    EXPECT_NEAR(d.commanded_torque(), -30.0, 1e-12);  // hold_max
    // The master back: its disable voltage ends the hold, torque off.
    d.on_frame(command(2, cia402::controlword::disable_voltage, 0), t + 60, out);
    d.on_frame(canopen::sync_frame(), t + 61, out);
    EXPECT_FALSE(d.holding());
    EXPECT_EQ(d.state(), cia402::State::switch_on_disabled);
    EXPECT_EQ(d.commanded_torque(), 0.0);
  }
}

}  // namespace
