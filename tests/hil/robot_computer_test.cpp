// The robot computer's cycle (firmware/rt RobotComputer: the drives' master and the
// controller) replayed in-process on the recorded lift start: the same commands as
// recorded, and not one heap allocation in any cycle after the controller's activation.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "ergolift/gen/paper/controller.hpp"
#include "ergolift/config/controller_config.hpp"
#include "ergolift/scenario/references.hpp"
#include "ergolift/platform/candump_log.hpp"
#include "ergolift/rt/robot_computer.hpp"
#include "ergolift/rt/trace.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift;
using S = gen::paper::Scenario;

TEST(RobotComputer, ReplaysTheLiftStartWithoutAllocatingInAnyCycle) {
  const std::string dir = std::string(ERGOLIFT_HIL_TRACES) + "/lift_start";
  const std::string scenario_path = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  platform::CandumpLog bus, feedback, expected;
  std::vector<rt::CycleRow> rows;
  std::string error;
  control::ControllerInputs<S> names_of;
  ASSERT_TRUE(platform::read_candump(dir + "/can.log", bus, error)) << error;
  ASSERT_TRUE(rt::read_cycles(dir + "/cycles.csv",
                              rt::value_names([&](auto f) { rt::visit_sensors<S>(names_of, f); }), rows, error))
      << error;
  rt::split_trace(bus, feedback, expected);

  const scenario::Scenario scenario = scenario::load_scenario(scenario_path);
  std::vector<std::string_view> joints(S::Robot::joint_names.begin(), S::Robot::joint_names.end());
  const std::vector<Eigen::VectorXd> postures = scenario::read_robot_postures(dir + "/references.yaml", joints);
  const platform::DrivesConfigResult drives = platform::load_drives_config(scenario_path);
  ASSERT_TRUE(drives.ok) << drives.error;
  auto computer = std::make_unique<rt::RobotComputer<S>>();
  ASSERT_TRUE(computer->configure(drives.config, config::controller_parameters<S>(scenario, postures), error)) << error;

  const std::int64_t t0 = feedback.frames.front().timestamp_ns;
  platform::ReplayTransport replay(std::move(feedback), expected.frames.size() + 16);
  auto in = std::make_unique<control::ControllerInputs<S>>();
  std::uint64_t allocations = 0;
  int counted = 0, ticks_ok = 0;
  for (const rt::CycleRow& row : rows) {
    rt::unpack([&](auto f) { rt::visit_sensors<S>(*in, f); }, row.values.data());
    replay.advance_to(row.now_ns - t0);
    const bool count = computer->active();  // every cycle after the activation
    const test::HeapCounter counter;
    const rt::CycleResult r = computer->cycle(row.phase, row.now_ns, *in, replay);
    if (count) {
      allocations += counter.allocations();
      ++counted;
    }
    ticks_ok += row.phase == rt::Phase::run && r.tick == control::TickStatus::ok;
  }
  EXPECT_EQ(ticks_ok, 100);
  EXPECT_EQ(counted, 99);
  EXPECT_EQ(allocations, 0u);
  const rt::CommandComparison c = rt::compare_commands(expected, replay.sent(), 0);
  EXPECT_TRUE(c.match) << c.first_mismatch;
  // The run cycles' sensors reached the controller with the drives' joints.
  EXPECT_EQ(computer->inputs().time, rows.back().values[0]);
}

}  // namespace
