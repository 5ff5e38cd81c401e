// The sim's link between the robot computer's DriveMaster and the simulated drives
// (host/sim/drives/drive_link.hpp), on the paper's drives section.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "drive_harness.hpp"
#include "ergolift/sim/drive_link.hpp"

namespace {

using namespace ergolift;

std::vector<std::string> paper_joint_names(const platform::DrivesConfig& c) {
  std::vector<std::string> names;
  for (const auto& j : c.joints) names.push_back(j.name);
  return names;
}

TEST(DriveLink, EnablesEveryDriveAndCarriesTorquesAndStatesThroughTheBus) {
  const platform::DrivesConfig config = test::paper_drives();
  const std::vector<std::string> names = paper_joint_names(config);
  sim::DriveLink link(config, names);
  const auto n = static_cast<Eigen::Index>(link.joint_count());
  ASSERT_EQ(n, 22);
  Eigen::VectorXd s0(n), s(n), s_dot(n), tau(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    s0(j) = 0.05 * static_cast<double>(j) - 0.4;
    s(j) = s0(j) + 0.01;
    s_dot(j) = 0.3 - 0.02 * static_cast<double>(j);
    tau(j) = 2.0 * std::sin(static_cast<double>(j));
  }
  std::int64_t now = 0;
  const std::int64_t period = 1'000'000;
  link.enable(s0, now, period);
  ASSERT_TRUE(link.all_enabled());
  for (Eigen::Index j = 0; j < n; ++j) EXPECT_NEAR(link.position(j), s0(j), 1e-4) << names[j];

  // One cycle: the command reaches the drives on SYNC; their answer reaches the master on
  // the next cycle.
  now += period;
  link.receive(now);
  link.send(tau, now);
  link.drives(s, s_dot, now + period / 10);
  now += period;
  link.receive(now);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto& scaling = config.joints[static_cast<std::size_t>(j)].scaling;
    // Target torque in thousandths of the rated joint torque (0x6071).
    const double torque_step = scaling.rated_torque * scaling.gear_ratio / 1000.0;
    EXPECT_NEAR(link.applied_torque(j), tau(j), 0.51 * torque_step) << names[j];
    EXPECT_NEAR(link.position(j), s(j), 1e-4) << names[j];
    EXPECT_NEAR(link.velocity(j), s_dot(j), 1e-3) << names[j];
  }
}

TEST(DriveLink, AJointWithoutADriveIsAnErrorNamingTheFileAndTheJoint) {
  const platform::DrivesConfig config = test::paper_drives();
  std::vector<std::string> names = paper_joint_names(config);
  names.back() = "r_wrist_yaw";
  try {
    sim::DriveLink link(config, names);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("paper.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("'r_wrist_yaw'"), std::string::npos) << what;
  }
}

}  // namespace
