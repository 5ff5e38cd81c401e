// The bare-metal test image: the paper scenario's controller, configured and activated from
// the scene the build machine compiled in (ergolift/baremetal/scene.hpp, written by
// ergolift-baremetal-scene), runs its cycles (tick, torque clamp, supervisor:
// ergolift/baremetal/cycle.hpp), then prints each tick's outcome and torques over
// semihosting, the torques as IEEE-754 bit patterns for an exact comparison with the build
// machine's, and the stack the cycles used. Nothing is printed between the cycles.
#include <cstdint>
#include <cstring>

#include "ergolift/gen/paper/controller.hpp"  // first: the controller is compiled once, in its library
#include "ergolift/baremetal/cycle.hpp"
#include "ergolift/baremetal/scene.hpp"
#include "ergolift/baremetal/scene_fields.hpp"
#include "semihosting.hpp"

extern "C" std::uint32_t __stack_limit[], __stack_top[];

namespace {

using S = ergolift::gen::paper::Scenario;
namespace scene = ergolift::baremetal::scene;
using ergolift::baremetal::semihosting::Line;
static_assert(scene::scenario == S::name, "the scene was written for another scenario");

constexpr int kJoints = S::Robot::n_joints;

// Static storage: the controller alone is larger than a stack should be.
ergolift::gen::paper::Controller controller;
ergolift::control::ControllerParameters<S> parameters;
ergolift::control::ControllerInputs<S> inputs;
ergolift::control::ControllerOutputs<S> outputs;
struct Tick {
  ergolift::baremetal::CycleResult cycle;
  int qp_iterations;
  double tau[kJoints];
};
Tick ticks[scene::ticks];

// The unused stack keeps this pattern; the deepest word that lost it is the stack's high
// water mark.
constexpr std::uint32_t kPaint = 0x5aa5c33cu;

__attribute__((noinline)) void paint_stack() {
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  // Below this function's frame, with room for the calls the loop may become (memset).
  for (std::uint32_t* p = __stack_limit; p < sp - 64; ++p) *p = kPaint;
}

std::uint32_t stack_used() {
  const std::uint32_t* p = __stack_limit;
  while (p < __stack_top && *p == kPaint) ++p;
  return static_cast<std::uint32_t>(__stack_top - p) * sizeof(std::uint32_t);
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace

int run_image() {
  Line line;
  if (!ergolift::baremetal::read_fields(parameters, scene::parameters, scene::parameter_count) ||
      !ergolift::baremetal::read_fields(inputs, scene::activation, scene::input_count)) {
    (line << "error: the compiled-in scene does not match the controller's fields").end();
    return 1;
  }
  if (controller.configure(parameters) != ergolift::control::ControllerStatus::ok ||
      controller.activate(inputs) != ergolift::control::ControllerStatus::ok) {
    (line << "error: the controller rejected the compiled-in scene").end();
    return 1;
  }
  paint_stack();
  {
    ergolift::baremetal::Cycle<S> cycle(controller, parameters);
    for (int k = 0; k < scene::ticks; ++k) {
      ergolift::baremetal::read_fields(inputs, scene::inputs[k], scene::input_count);
      ticks[k].cycle = cycle.step(inputs, outputs);
      ticks[k].qp_iterations = outputs.qp_iterations;
      for (int j = 0; j < kJoints; ++j) ticks[k].tau[j] = outputs.tau_robot(j);
    }
  }
  const std::uint32_t stack = stack_used();

  (line << "ergolift-baremetal: scenario " << S::name << ", " << scene::ticks << " cycles").end();
  (line << "static controller " << static_cast<unsigned>(sizeof controller) << " bytes, parameters "
        << static_cast<unsigned>(sizeof parameters) << ", inputs " << static_cast<unsigned>(sizeof inputs)
        << ", outputs " << static_cast<unsigned>(sizeof outputs))
      .end();
  bool ok = true;
  for (int k = 0; k < scene::ticks; ++k) {
    const Tick& t = ticks[k];
    line << "tick " << k << " status " << static_cast<int>(t.cycle.tick) << " iterations " << t.qp_iterations
         << " clamped " << t.cycle.torques_clamped << " supervisor " << static_cast<int>(t.cycle.state)
         << " tau";
    for (int j = 0; j < kJoints; ++j) (line << " ").hex(bits(t.tau[j]));
    line.end();
    ok = ok && t.cycle.tick == ergolift::control::TickStatus::ok;
  }
  (line << "stack " << static_cast<unsigned>(stack) << " bytes used by the cycles, of "
        << static_cast<unsigned>((__stack_top - __stack_limit) * sizeof(std::uint32_t)))
      .end();
  return ok ? 0 : 1;
}
