// The robot computer's drives (firmware/rt DriveBus) against the simulated drives
// (host/sim/drives SimulatedDrives) on an in-memory bus, with the paper's drives section.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "drive_harness.hpp"
#include "ergolift/platform/memory_bus.hpp"
#include "ergolift/rt/drive_bus.hpp"
#include "ergolift/sim/simulated_drives.hpp"

namespace {

using namespace ergolift;

std::vector<std::string> paper_joint_names(const platform::DrivesConfig& c) {
  std::vector<std::string> names;
  for (const auto& j : c.joints) names.push_back(j.name);
  return names;
}

struct Bench {
  explicit Bench(const platform::DrivesConfig& config)
      : names(paper_joint_names(config)), bus(kinds(config)), drives(config, names) {
    master_end = &bus.attach(4096);
    drives_end = &bus.attach(4096);
    std::string error;
    EXPECT_TRUE(master.configure(config, names, error)) << error;
  }
  static std::vector<can::pdo::BusKind> kinds(const platform::DrivesConfig& c) {
    std::vector<can::pdo::BusKind> k;
    for (const auto& b : c.buses) k.push_back(b.kind);
    return k;
  }
  // One cycle: the master reads and commands at `now`, the drives answer at now + 0.1 ms.
  void cycle(std::int64_t now, const double* tau, const Eigen::VectorXd& s, const Eigen::VectorXd& s_dot) {
    bus.set_time(now);
    master.receive(*master_end, now);
    master.send(*master_end, tau, now);
    bus.set_time(now + 100'000);
    drives.set_joints(s, s_dot);
    drives.take(*drives_end, now + 100'000);
    drives.answer(*drives_end, now + 100'000);
  }
  std::vector<std::string> names;
  platform::MemoryBus bus;
  platform::MemoryBus::Endpoint* master_end = nullptr;
  platform::MemoryBus::Endpoint* drives_end = nullptr;
  rt::DriveBus master;
  sim::SimulatedDrives drives;
};

TEST(DriveBus, EnablesEveryDriveAndCarriesTorquesAndStatesThroughTheBus) {
  const platform::DrivesConfig config = test::paper_drives();
  Bench b(config);
  const auto n = static_cast<Eigen::Index>(b.master.joint_count());
  ASSERT_EQ(n, 22);
  Eigen::VectorXd s0(n), s(n), s_dot(n), tau(n), zero = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    s0(j) = 0.05 * static_cast<double>(j) - 0.4;
    s(j) = s0(j) + 0.01;
    s_dot(j) = 0.3 - 0.02 * static_cast<double>(j);
    tau(j) = 2.0 * std::sin(static_cast<double>(j));
  }
  std::int64_t now = 0;
  const std::int64_t period = 1'000'000;
  b.drives.power_on(*b.drives_end, now);
  int cycles = 0;
  for (; cycles < 1000; ++cycles) {
    now += period;
    b.bus.set_time(now);
    b.master.receive(*b.master_end, now);
    if (b.master.ready()) break;
    b.master.send(*b.master_end, nullptr, now);
    b.drives.set_joints(s0, zero);
    b.drives.take(*b.drives_end, now + 100'000);
    b.drives.answer(*b.drives_end, now + 100'000);
  }
  ASSERT_TRUE(b.master.ready()) << "not enabled in " << cycles << " cycles";
  for (Eigen::Index j = 0; j < n; ++j) EXPECT_NEAR(b.master.position(j), s0(j), 1e-4) << b.names[j];
  // A second update at the same time changes nothing (the bus is read once per cycle).
  b.master.update(now);
  EXPECT_TRUE(b.master.ready());

  // One cycle: the command reaches the drives on SYNC; their answer, carrying the joint
  // state they were given, reaches the master on the next cycle.
  b.cycle(now, tau.data(), s, s_dot);
  now += period;
  b.bus.set_time(now);
  b.master.receive(*b.master_end, now);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto& scaling = config.joints[static_cast<std::size_t>(j)].scaling;
    // Target torque in thousandths of the rated joint torque (0x6071).
    const double torque_step = scaling.rated_torque * scaling.gear_ratio / 1000.0;
    EXPECT_NEAR(b.drives.applied_torque(j), tau(j), 0.51 * torque_step) << b.names[j];
    EXPECT_NEAR(b.master.position(j), s(j), 1e-4) << b.names[j];
    EXPECT_NEAR(b.master.velocity(j), s_dot(j), 1e-3) << b.names[j];
  }
  EXPECT_EQ(b.master.send_failures(), 0u);
}

TEST(DriveBus, AJointWithoutADriveIsAnErrorNamingTheFileAndTheJoint) {
  const platform::DrivesConfig config = test::paper_drives();
  std::vector<std::string> names = paper_joint_names(config);
  names.back() = "r_wrist_yaw";
  rt::DriveBus master;
  std::string error;
  EXPECT_FALSE(master.configure(config, names, error));
  EXPECT_NE(error.find("paper.yaml"), std::string::npos) << error;
  EXPECT_NE(error.find("'r_wrist_yaw'"), std::string::npos) << error;
  try {
    sim::SimulatedDrives drives(config, names);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), error);
  }
}

}  // namespace
