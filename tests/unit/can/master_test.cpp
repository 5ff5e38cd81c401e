// The CANopen master against simulated CiA 402 drives on an in-memory bus: the enable
// sequence, scaling end to end, and every fault of issue 8 detected and reported with its
// joint and bus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "drive_harness.hpp"

namespace {

using namespace ergolift;
using can::condition::bus_off;
using ergolift::test::DriveHarness;

std::size_t joint_index(const platform::DrivesConfig& c, const std::string& name) {
  for (std::size_t j = 0; j < c.joints.size(); ++j)
    if (c.joints[j].name == name) return j;
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

bool has_event(const std::vector<can::Event>& events, can::EventKind kind, std::size_t joint,
               std::size_t bus) {
  return std::any_of(events.begin(), events.end(), [&](const can::Event& e) {
    return e.kind == kind && e.joint == joint && e.bus == bus;
  });
}

platform::DrivesConfig classic_two_drives() {
  const auto r = platform::parse_drives_config(R"(
drives:
  buses:
    - {name: arm, interface: can0, kind: can, bitrate: 1000000}
  joints:
    elbow: {bus: arm, node: 3, counts_per_revolution: 4096, gear_ratio: 50, rated_torque: 0.2}
    wrist: {bus: arm, node: 7, counts_per_revolution: 4096, gear_ratio: 50, rated_torque: 0.2, sign: -1, offset: 0.1}
)", "classic.yaml");
  EXPECT_TRUE(r.ok) << r.error;
  return r.config;
}

TEST(DriveMaster, EnablesTheTwentyTwoPaperDrivesThroughTheStateMachine) {
  DriveHarness h(test::paper_drives());
  ASSERT_EQ(h.master().joint_count(), 22u);
  h.steps(5);
  for (std::size_t j = 0; j < 22; ++j) {
    EXPECT_EQ(h.master().joint(j).status, can::JointStatus::disabled);
    EXPECT_EQ(h.drive(j).state(), can::cia402::State::switch_on_disabled);
  }
  h.master().request_enable();
  int cycles = 0;
  while (!h.master().all_enabled() && cycles < 50) {
    h.step();
    ++cycles;
  }
  ASSERT_TRUE(h.master().all_enabled()) << "after " << cycles << " cycles";
  EXPECT_LE(cycles, 10);
  for (std::size_t j = 0; j < 22; ++j) {
    EXPECT_EQ(h.drive(j).state(), can::cia402::State::operation_enabled);
    EXPECT_EQ(h.drive(j).nmt(), can::canopen::NmtState::operational);
    EXPECT_EQ(h.drive(j).mode(), can::cia402::kCyclicSynchronousTorque);
    EXPECT_EQ(h.drive(j).last_transition(), 4);
    EXPECT_EQ(h.master().joint(j).conditions, 0) << j;
  }
  h.master().request_disable();
  h.steps(3);
  for (std::size_t j = 0; j < 22; ++j) {
    EXPECT_EQ(h.drive(j).state(), can::cia402::State::switch_on_disabled);
    EXPECT_EQ(h.drive(j).last_transition(), 9);
    EXPECT_EQ(h.master().joint(j).status, can::JointStatus::disabled);
  }
  EXPECT_EQ(h.overruns(), 0u);
}

TEST(DriveMaster, QuickStopThenEnableAgain) {
  DriveHarness h(test::paper_drives());
  h.torques().assign(22, 1.0);
  h.master().request_enable();
  h.steps(10);
  ASSERT_TRUE(h.master().all_enabled());
  h.master().request_quick_stop();
  h.steps(3);
  for (std::size_t j = 0; j < 22; ++j) {
    EXPECT_EQ(h.drive(j).state(), can::cia402::State::quick_stop_active);
    EXPECT_EQ(h.drive(j).last_transition(), 11);
    EXPECT_EQ(h.drive(j).commanded_torque(), 0.0);
  }
  h.master().request_enable();  // 12 (disable voltage), then 2, 3, 4
  h.steps(8);
  EXPECT_TRUE(h.master().all_enabled());
}

TEST(DriveMaster, CarriesTorqueAndFeedbackInSiUnitsBothWays) {
  for (const auto& config : {test::paper_drives(), classic_two_drives()}) {
    DriveHarness h(config);
    const std::size_t n = config.joints.size();
    h.torques().assign(n, 0.0);
    h.master().request_enable();
    h.steps(10);
    ASSERT_TRUE(h.master().all_enabled());
    for (std::size_t j = 0; j < n; ++j) {
      h.torques()[j] = 3.0 - 0.5 * static_cast<double>(j);
      h.drive(j).set_joint_state(0.1 * j - 0.7, 0.3 - 0.05 * j, -2.0 + 0.25 * j);
    }
    h.steps(2);  // command out on SYNC k, feedback of SYNC k read at k+1
    for (std::size_t j = 0; j < n; ++j) {
      const auto& s = config.joints[j].scaling;
      const auto& fb = h.master().joint(j);
      EXPECT_TRUE(fb.fresh);
      EXPECT_NEAR(fb.position, 0.1 * j - 0.7, s.radians_per_count()) << config.joints[j].name;
      EXPECT_NEAR(fb.velocity, 0.3 - 0.05 * j, s.radians_per_count());
      EXPECT_NEAR(fb.torque, -2.0 + 0.25 * j, s.joint_newton_metres_per_permille());
      EXPECT_NEAR(h.drive(j).commanded_torque(), 3.0 - 0.5 * j,
                  s.joint_newton_metres_per_permille())
          << config.joints[j].name;
    }
  }
}

TEST(DriveMaster, UnknownIdentifiersAreCountedAndIgnored) {
  DriveHarness h(classic_two_drives());
  h.master().request_enable();
  h.steps(10);
  ASSERT_TRUE(h.master().all_enabled());
  can::Frame f;
  f.bus = 0;
  f.timestamp_ns = h.now_ns();
  for (std::uint32_t id : {0x123u, 0x585u /* SDO of a node we do not have */, 0x183u + 1}) {
    f.id = id;
    f.length = 8;
    h.inject(f);
  }
  h.step();
  EXPECT_EQ(h.master().bus(0).unknown_ids, 3u);
  EXPECT_EQ(h.master().bus(0).last_unknown_id, 0x184u);
  EXPECT_TRUE(h.master().all_enabled());
}

TEST(DriveMaster, WrongLengthIsReportedWithJointAndBusThenFeedbackGoesMissing) {
  DriveHarness h(classic_two_drives());
  h.master().request_enable();
  h.steps(10);
  ASSERT_TRUE(h.master().all_enabled());
  h.drain_events();
  h.drive(1).set_tpdo1_length(6);
  h.steps(4);
  const auto events = h.drain_events();
  EXPECT_TRUE(has_event(events, can::EventKind::wrong_length, 1, 0));
  EXPECT_TRUE(has_event(events, can::EventKind::feedback_missing, 1, 0));
  EXPECT_GE(h.master().bus(0).wrong_length, 3u);  // 4 cycles, the first TPDO was in flight
  EXPECT_NE(h.master().joint(1).conditions & can::condition::wrong_length, 0);
  EXPECT_NE(h.master().joint(1).conditions & can::condition::feedback_missing, 0);
  EXPECT_EQ(h.master().joint(1).status, can::JointStatus::fault);
  EXPECT_EQ(h.master().joint(0).status, can::JointStatus::ok);
}

TEST(DriveMaster, FeedbackMissingForNCyclesAndRecovery) {
  const auto config = test::paper_drives();
  DriveHarness h(config);
  h.master().request_enable();
  h.steps(10);
  ASSERT_TRUE(h.master().all_enabled());
  h.drain_events();
  const std::size_t knee = joint_index(config, "l_knee");
  h.drive(knee).set_feedback_enabled(false);
  h.step();  // the TPDO answering the last SYNC is already on the bus
  EXPECT_TRUE(h.master().joint(knee).fresh);
  h.steps(2);
  EXPECT_EQ(h.master().joint(knee).conditions & can::condition::feedback_missing, 0);
  EXPECT_FALSE(h.master().joint(knee).fresh);
  h.step();  // the third cycle without feedback (feedback_timeout_cycles = 3)
  EXPECT_NE(h.master().joint(knee).conditions & can::condition::feedback_missing, 0);
  EXPECT_EQ(h.master().joint(knee).status, can::JointStatus::fault);
  auto events = h.drain_events();
  EXPECT_TRUE(has_event(events, can::EventKind::feedback_missing, knee, config.joints[knee].bus));
  h.drive(knee).set_feedback_enabled(true);
  h.steps(2);
  EXPECT_EQ(h.master().joint(knee).status, can::JointStatus::ok);
  events = h.drain_events();
  EXPECT_TRUE(has_event(events, can::EventKind::recovered, knee, config.joints[knee].bus));
}

TEST(DriveMaster, HeartbeatLoss) {
  const auto config = test::paper_drives();
  DriveHarness h(config);
  h.master().request_enable();
  h.steps(10);
  h.drain_events();
  const std::size_t elbow = joint_index(config, "r_elbow");
  h.drive(elbow).set_heartbeat_enabled(false);
  h.steps(140);
  EXPECT_EQ(h.master().joint(elbow).conditions & can::condition::heartbeat_lost, 0);
  h.steps(80);  // past 150 ms after the last heartbeat
  EXPECT_NE(h.master().joint(elbow).conditions & can::condition::heartbeat_lost, 0);
  EXPECT_EQ(h.master().joint(elbow).status, can::JointStatus::fault);
  const auto events = h.drain_events();
  EXPECT_TRUE(has_event(events, can::EventKind::heartbeat_lost, elbow, config.joints[elbow].bus));
  for (std::size_t j = 0; j < config.joints.size(); ++j) {
    if (j != elbow) {
      EXPECT_EQ(h.master().joint(j).status, can::JointStatus::ok) << j;
    }
  }
}

TEST(DriveMaster, EmergencyFaultAndResetThroughTheStateMachine) {
  const auto config = test::paper_drives();
  DriveHarness h(config);
  h.master().request_enable();
  h.steps(10);
  h.drain_events();
  const std::size_t hip = joint_index(config, "r_hip_roll");
  std::vector<can::Frame> out;
  h.drive(hip).inject_fault(0x2310, h.now_ns(), out);
  for (const auto& f : out) h.inject(f);
  h.steps(3);
  const auto& fb = h.master().joint(hip);
  EXPECT_NE(fb.conditions & can::condition::emergency, 0);
  EXPECT_NE(fb.conditions & can::condition::drive_fault, 0);
  EXPECT_EQ(fb.emergency_code, 0x2310);
  EXPECT_EQ(fb.state, can::cia402::State::fault);
  EXPECT_EQ(fb.status, can::JointStatus::fault);
  EXPECT_NEAR(h.drive(hip).commanded_torque(), 0.0, 0.0);
  auto events = h.drain_events();
  EXPECT_TRUE(has_event(events, can::EventKind::emergency, hip, config.joints[hip].bus));
  EXPECT_TRUE(has_event(events, can::EventKind::drive_fault, hip, config.joints[hip].bus));
  // No automatic reset: the drive stays in fault until enable is asked again.
  h.steps(5);
  EXPECT_EQ(h.drive(hip).state(), can::cia402::State::fault);
  h.master().request_enable();
  h.steps(8);
  EXPECT_EQ(h.drive(hip).state(), can::cia402::State::operation_enabled);
  EXPECT_EQ(h.master().joint(hip).status, can::JointStatus::ok);
  events = h.drain_events();
  EXPECT_TRUE(has_event(events, can::EventKind::emergency_cleared, hip, config.joints[hip].bus));
}

TEST(DriveMaster, BusOffErrorFrameMarksEveryJointOfThatBus) {
  const auto config = test::paper_drives();
  DriveHarness h(config);
  h.master().request_enable();
  h.steps(10);
  h.drain_events();
  const std::size_t leg_bus = config.joints[joint_index(config, "l_knee")].bus;
  can::Frame error;
  error.flags = can::frame_flag::error;
  error.id = can::error_class::bus_off;
  error.length = 8;
  error.bus = static_cast<std::uint8_t>(leg_bus);
  error.timestamp_ns = h.now_ns();
  h.inject(error);
  h.master().receive(error);  // no drive answers on a bus that is off: deliver it directly
  h.master().update(h.now_ns());
  for (std::size_t j = 0; j < config.joints.size(); ++j) {
    const bool on_bus = config.joints[j].bus == leg_bus;
    EXPECT_EQ((h.master().joint(j).conditions & bus_off) != 0, on_bus) << config.joints[j].name;
  }
  auto events = h.drain_events();
  EXPECT_TRUE(std::any_of(events.begin(), events.end(), [&](const can::Event& e) {
    return e.kind == can::EventKind::bus_off && e.bus == leg_bus;
  }));
  error.id = can::error_class::restarted;
  error.timestamp_ns = h.now_ns() + 1;
  h.master().receive(error);
  h.steps(2);
  for (std::size_t j = 0; j < config.joints.size(); ++j)
    EXPECT_EQ(h.master().joint(j).conditions & bus_off, 0);
  EXPECT_GE(h.master().bus(leg_bus).error_frames, 1u);
}

TEST(DriveMaster, FramesOutOfOrderAreReportedAndDropped) {
  DriveHarness h(classic_two_drives());
  h.master().request_enable();
  h.steps(10);
  h.drain_events();
  can::Frame late;
  late.id = 0x180 + 7;
  late.length = 8;
  late.bus = 0;
  late.timestamp_ns = h.now_ns() - 5'000'000;  // 5 ms older than what was already seen
  h.master().receive(late);
  EXPECT_EQ(h.master().bus(0).out_of_order, 1u);
  h.master().update(h.now_ns());
  EXPECT_NE(h.master().joint(1).conditions & can::condition::out_of_order, 0);
  const auto events = h.drain_events();
  EXPECT_TRUE(has_event(events, can::EventKind::out_of_order, 1, 0));
}

TEST(DriveMaster, ARebootedDriveIsStartedAndEnabledAgain) {
  const auto config = test::paper_drives();
  DriveHarness h(config);
  h.master().request_enable();
  h.steps(10);
  ASSERT_TRUE(h.master().all_enabled());
  h.drain_events();
  const std::size_t ankle = joint_index(config, "l_ankle_roll");
  std::vector<can::Frame> out;
  h.drive(ankle).power_on(h.now_ns(), out);  // power cycle: boot-up message, pre-operational
  for (const auto& f : out) h.inject(f);
  h.step();
  EXPECT_NE(h.master().joint(ankle).status, can::JointStatus::ok);
  const auto events = h.drain_events();
  EXPECT_TRUE(std::any_of(events.begin(), events.end(), [&](const can::Event& e) {
    return e.kind == can::EventKind::nmt_state && e.joint == ankle && e.value == 0x00;
  }));
  h.steps(8);
  EXPECT_EQ(h.drive(ankle).nmt(), can::canopen::NmtState::operational);
  EXPECT_EQ(h.drive(ankle).state(), can::cia402::State::operation_enabled);
  EXPECT_TRUE(h.master().all_enabled());
}

TEST(DriveMaster, ConfigureRejectsBadPlans) {
  test::Master m;
  test::Master::Config c;
  c.bus_count = 1;
  c.joint_count = 2;
  c.joints[0] = {0, 5, {}};
  c.joints[1] = {0, 5, {}};
  EXPECT_EQ(m.configure(c), can::ConfigStatus::duplicate_node_id);
  c.joints[1].node = 0;
  EXPECT_EQ(m.configure(c), can::ConfigStatus::bad_node_id);
  c.joints[1] = {1, 6, {}};
  EXPECT_EQ(m.configure(c), can::ConfigStatus::bad_bus_index);
  c.joints[1] = {0, 6, {}};
  c.buses[0].pack_commands = true;
  EXPECT_EQ(m.configure(c), can::ConfigStatus::packing_needs_canfd);
  c.buses[0].kind = can::pdo::BusKind::canfd;
  EXPECT_EQ(m.configure(c), can::ConfigStatus::ok);
  c.joints[1].scaling.gear_ratio = -1.0;
  EXPECT_EQ(m.configure(c), can::ConfigStatus::bad_scaling);
}

TEST(DriveMaster, TheTickAllocatesNothing) {
  DriveHarness h(test::paper_drives());
  h.torques().assign(22, 1.0);
  h.master().request_enable();
  h.steps(2000);  // includes the enable sequence, NMT, heartbeats and 2 s of torque control
  EXPECT_TRUE(h.master().all_enabled());
  EXPECT_EQ(h.master_allocations(), 0u);
}

}  // namespace
