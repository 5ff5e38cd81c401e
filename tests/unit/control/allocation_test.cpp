// The tick allocates nothing: 10⁵ ticks of the paper scenario with moving inputs.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "ergolift/gen/paper/controller.hpp"
// (first: the controller is compiled once, in its own library)
#include "ergolift/config/standing_scene.hpp"
#include "ergolift/heap_counter.hpp"

namespace {

using namespace ergolift;
using S = gen::paper::Scenario;

TEST(ControllerAllocation, NoHeapInHundredThousandTicks) {
  const scenario::Scenario scenario =
      scenario::load_scenario(std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml");
  auto scene = config::StandingScene<S>::make(scenario);
  auto controller = std::make_unique<control::CollaborativeController<S>>();
  ASSERT_EQ(controller->configure(scene.parameters), control::ControllerStatus::ok);
  ASSERT_EQ(controller->activate(scene.inputs), control::ControllerStatus::ok);
  auto in = scene.inputs;
  control::ControllerOutputs<S> out;
  int ok = 0;
  HeapCounter counter;
  for (int k = 0; k < 100000; ++k) {
    scene.sway(1e-3 * k, in);  // every matrix changes every tick
    ok += controller->tick(in, out) == control::TickStatus::ok;
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_EQ(counter.deallocations(), 0u);
  EXPECT_GT(ok, 99000);
}

#ifdef ERGOLIFT_RTSAN
// The tick runs inside a RealtimeScope: under RealtimeSanitizer's runtime, which this program
// links, an allocation anywhere in it ends the process. The one code of the caller's the
// tick calls is its clock: a clock that allocates shows the scope is there.
std::uint64_t allocating_clock() noexcept {
  static void* (*volatile allocate)(std::size_t) = std::malloc;
  static void (*volatile release)(void*) = std::free;
  release(allocate(16));
  return 0;
}

TEST(ControllerAllocation, AnAllocationInTheTickEndsTheProcessUnderRealtimeSanitizer) {
  const scenario::Scenario scenario =
      scenario::load_scenario(std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml");
  auto scene = config::StandingScene<S>::make(scenario);
  auto controller = std::make_unique<control::CollaborativeController<S>>();
  ASSERT_EQ(controller->configure(scene.parameters, allocating_clock), control::ControllerStatus::ok);
  ASSERT_EQ(controller->activate(scene.inputs), control::ControllerStatus::ok);
  control::ControllerOutputs<S> out;
  EXPECT_DEATH((void)controller->tick(scene.inputs, out),
               "call to real-time unsafe function `malloc`");
}
#endif

}  // namespace
