// What the robot computer's cycle does besides the controller's tick, 10^5 times with the
// heap counted: the person's state taken through the DDS reader's seqlock hand-off while a
// writer thread publishes into it and turned into the controller's inputs, the robot's own
// estimates (estimation::OwnEstimates: the base, the person carried forward and registered to
// the world, the box), the events pushed into the telemetry queue a logger thread drains, and
// the clock's histogram. No allocation.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "ergolift/control/human_inputs.hpp"
#include "ergolift/estimation/own_estimates.hpp"
#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/handoff/spsc_queue.hpp"
#include "ergolift/platform/dds/human_state_reader.hpp"
#include "ergolift/platform/latency_histogram.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift;
using S = gen::paper::Scenario;

struct Event {
  std::uint64_t cycle;
  std::uint32_t kind;
};

TEST(RobotComputerCycle, TheHandOffTheEstimatorsAndTheTelemetryQueueAllocateNothingOver1e5Cycles) {
  constexpr int kCycles = 100'000;
  platform::dds::HumanStateBox box;
  platform::dds::HumanStateMonitor monitor(box, 50'000'000);
  auto queue = std::make_unique<handoff::SpscQueue<Event, 1024>>();
  auto estimates = std::make_unique<estimation::OwnEstimates<S>>();
  auto start = std::make_unique<control::ControllerInputs<S>>();
  start->q_robot.p_IB = {-0.5, 0.0, 0.6};
  start->q_human.p_IB = {0.5, 0.0, 0.9};
  start->q_object.p_IB = {0.0, 0.0, 0.5};
  estimates->reset(*start, Eigen::Matrix3d::Identity(), 0.5);
  std::atomic<bool> done{false};
  // Writer: a sample every 10 µs or so; reader side: the logger draining the queue.
  std::thread writer([&] {
    platform::dds::HumanStateSample sample;
    sample.state.n_joints = S::Human::n_joints;
    sample.state.flags = msg::kShoesValid;
    for (std::uint64_t k = 1; !done.load(std::memory_order_relaxed); ++k) {
      sample.state.sequence_number = k;
      sample.state.publish_stamp_ns = static_cast<std::int64_t>(k) * 10'000;
      box.store(sample);
      std::this_thread::sleep_for(std::chrono::microseconds(10));
    }
  });
  std::uint64_t drained = 0;
  std::thread logger([&] {
    Event e{};
    while (!done.load(std::memory_order_acquire)) {
      while (queue->pop(e)) ++drained;
      std::this_thread::yield();
    }
  });
  platform::LatencyHistogram<10'000> ages;
  std::uint64_t seen = 0, converted = 0;
  control::ShoeFrames shoes;
  ASSERT_TRUE(control::find_shoe_frames<S>(control::kDefaultShoeFrames, shoes));
  auto inputs = std::make_unique<control::ControllerInputs<S>>();
  auto ws_human = std::make_unique<rbd::Workspace<S::Human>>();
  test::HeapCounter counter;
  for (int k = 0; k < kCycles; ++k) {
    const auto& v = monitor.poll(static_cast<std::int64_t>(k) * 1'000'000);
    seen += v.is_new;
    if (v.is_new) converted += control::human_inputs<S>(v.state, shoes, *ws_human, *inputs) == control::HumanInputStatus::ok;
    ages.add(v.age_ns);
    inputs->q_robot.s(0) = 0.1 * std::sin(1e-3 * k);
    inputs->nu_human.setConstant(1e-3);
    estimates->update(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), {300.0, 300.0}, 1e-3 * (k % 10), *inputs);
    (void)queue->push({static_cast<std::uint64_t>(k), 1u});
  }
  const auto allocations = counter.allocations();
  done.store(true, std::memory_order_release);
  writer.join();
  logger.join();
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(seen, 0u);  // the hand-off delivered samples while the writer ran
  EXPECT_EQ(converted, seen);
  EXPECT_EQ(ages.count(), static_cast<std::uint64_t>(kCycles));
  EXPECT_GT(drained + queue->dropped(), 0u);
}

}  // namespace
