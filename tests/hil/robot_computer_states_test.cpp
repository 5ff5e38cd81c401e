// The robot computer's cycle (RobotComputer: drives, checks, controller, clamp, supervisor)
// walked through every state of its supervisor on the in-memory bus against the simulated
// drives — hold, collaborate, safe_hold (the person's data stale), hold again, hold_alone
// (the person's shoes back to their body weight), hold, collaborate, fault (an EMCY) and the
// controlled lowering after it —
// with not one heap allocation in any run cycle after the controller's activation.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ergolift/gen/paper/controller.hpp"
#include "ergolift/config/controller_config.hpp"
#include "ergolift/config/safety_config.hpp"
#include "ergolift/platform/candump_log.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "ergolift/platform/memory_bus.hpp"
#include "ergolift/rt/robot_computer.hpp"
#include "ergolift/rt/trace.hpp"
#include "ergolift/scenario/references.hpp"
#include "ergolift/sim/simulated_drives.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift;
using S = gen::paper::Scenario;
using safety::SupervisorState;

TEST(RobotComputer, WalksEverySupervisorStateWithoutAllocatingInAnyCycle) {
  const std::string dir = std::string(ERGOLIFT_HIL_TRACES) + "/lift_start";
  const std::string scenario_path = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  // The lift's first run cycle's sensors as its tick saw them (the joints from the recorded
  // drives' feedback), held for the whole test.
  std::vector<rt::CycleRow> rows;
  platform::CandumpLog bus_log, feedback, expected;
  std::string error;
  control::ControllerInputs<S> names_of;
  ASSERT_TRUE(platform::read_candump(dir + "/can.log", bus_log, error)) << error;
  ASSERT_TRUE(rt::read_cycles(dir + "/cycles.csv",
                              rt::value_names([&](auto f) { rt::visit_sensors<S>(names_of, f); }), rows, error))
      << error;
  rt::split_trace(bus_log, feedback, expected);
  const scenario::Scenario scenario = scenario::load_scenario(scenario_path);
  std::vector<std::string_view> joints(S::Robot::joint_names.begin(), S::Robot::joint_names.end());
  const std::vector<Eigen::VectorXd> postures = scenario::read_robot_postures(dir + "/references.yaml", joints);
  const platform::DrivesConfigResult drives_config = platform::load_drives_config(scenario_path);
  ASSERT_TRUE(drives_config.ok) << drives_config.error;
  safety::SafetyParameters safety = config::safety_parameters(scenario.parameters, scenario.path + ": ");
  safety.supervisor.hold_ticks = 50;
  safety.supervisor.recover_ticks = 50;
  safety.supervisor.fault_lower_ticks = 50;
  safety.person.release_load_fraction = 0.25;  // the release watch on for hold_alone
  auto computer = std::make_unique<rt::RobotComputer<S>>();
  ASSERT_TRUE(computer->configure(drives_config.config, config::controller_parameters<S>(scenario, postures), error,
                                  nullptr, safety))
      << error;

  auto in = std::make_unique<control::ControllerInputs<S>>();
  {
    auto replayed = std::make_unique<rt::RobotComputer<S>>();
    ASSERT_TRUE(replayed->configure(drives_config.config, config::controller_parameters<S>(scenario, postures), error))
        << error;
    const std::int64_t t0 = feedback.frames.front().timestamp_ns;
    platform::ReplayTransport replay(std::move(feedback), expected.frames.size() + 16);
    for (const rt::CycleRow& row : rows) {
      rt::unpack([&](auto f) { rt::visit_sensors<S>(*in, f); }, row.values.data());
      replay.advance_to(row.now_ns - t0);
      replayed->cycle(row.phase, row.now_ns, *in, replay);
      if (replayed->active()) break;
    }
    ASSERT_TRUE(replayed->active());
    *in = replayed->inputs();
  }

  std::vector<can::pdo::BusKind> kinds;
  for (const auto& b : drives_config.config.buses) kinds.push_back(b.kind);
  platform::MemoryBus bus(kinds);
  platform::Transport& master = bus.attach(4096);
  platform::Transport& drive_side = bus.attach(4096);
  sim::SimulatedDrives drives(drives_config.config, {S::Robot::joint_names.begin(), S::Robot::joint_names.end()});
  const Eigen::VectorXd s = in->q_robot.s;
  const Eigen::VectorXd s_dot = in->nu_robot.tail<S::Robot::n_joints>();

  constexpr std::int64_t period = 1'000'000;
  std::int64_t now = 0;
  bus.set_time(now);
  drives.power_on(drive_side, now);
  auto cycle = [&](rt::Phase phase, const rt::CycleContext& context, std::uint64_t* allocations) {
    now += period;
    drives.set_joints(s, s_dot);
    bus.set_time(now);
    rt::CycleResult r;
    {
      const test::HeapCounter counter;
      r = computer->cycle(phase, now, *in, master, context);
      if (allocations != nullptr) *allocations += counter.allocations();
    }
    drives.take(drive_side, now);
    bus.set_time(now + period / 10);
    drives.answer(drive_side, now + period / 10);
    return r;
  };
  int enabling = 0;
  while (!cycle(rt::Phase::hold, {}, nullptr).ready) ASSERT_LT(++enabling, 1000) << "the drives never enabled";

  // The person's shoes carrying their body weight alone: their hands carry nothing.
  const Eigen::VectorXd shoes = in->shoe_wrenches;
  auto unload_hands = [&] {
    const double body = S::Human::total_mass * -S::Human::gravity[2] + in->human_momentum_rate(2);
    in->shoe_wrenches(2) = in->shoe_wrenches(8) = 0.5 * body;
  };

  std::uint64_t allocations = 0;
  int counted = 0;
  std::set<SupervisorState> visited;
  std::vector<std::pair<int, SupervisorState>> entered;
  for (int k = 0; k < 1800; ++k) {
    rt::CycleContext context;
    context.person_fresh = !(k >= 200 && k < 300);  // stale for 100 cycles
    in->shoe_wrenches = shoes;
    if (k >= 500 && k < 600) unload_hands();
    if (k == 900) drives.inject_fault(0, 0x2310, now);
    const bool count = computer->active();
    const rt::CycleResult r = cycle(rt::Phase::run, context, count ? &allocations : nullptr);
    counted += count;
    visited.insert(computer->supervisor().state());
    if (r.transition.changed) entered.emplace_back(k, r.transition.to);
  }
  std::string path;
  for (const auto& [k, state] : entered) path += std::to_string(k) + ":" + safety::to_string(state) + " ";
  for (SupervisorState state : {SupervisorState::hold, SupervisorState::collaborate, SupervisorState::safe_hold,
                                SupervisorState::hold_alone, SupervisorState::fault, SupervisorState::controlled_lower})
    EXPECT_TRUE(visited.count(state)) << safety::to_string(state) << " never visited: " << path;
  EXPECT_EQ(computer->supervisor().state(), SupervisorState::controlled_lower) << path;
  EXPECT_TRUE(computer->controller().lowered()) << "psi not down after the lowering";
  EXPECT_GE(counted, 1199);
  EXPECT_EQ(allocations, 0u) << path;
}

}  // namespace
