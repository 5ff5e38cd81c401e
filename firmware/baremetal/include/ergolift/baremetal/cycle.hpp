#pragma once
// One control cycle of the bare-metal image, run by the image on the target and by the
// scene writer on the build machine from the same inputs, so that only the arithmetic of
// the two machines differs: as the robot computer's cycle (rt/robot_computer.hpp) without
// its drives, the controller ticks as the supervisor's state asks, its torques are clamped
// (safety::TorqueClamp) and the supervisor steps on the cycle's facts, the drives taken as
// enabled and every input as fresh and valid (the image has no bus and no person). The
// safety parameters are the scenario's defaults: the paper's scenario sets none of its own.
// Allocation-free, as the tick.
#include <cmath>

#include "ergolift/control/controller.hpp"
#include "ergolift/safety/safety_parameters.hpp"
#include "ergolift/safety/supervisor.hpp"
#include "ergolift/safety/torque_clamp.hpp"

namespace ergolift::baremetal {

struct CycleResult {
  control::TickStatus tick = control::TickStatus::not_active;
  int torques_clamped = 0;
  safety::SupervisorState state = safety::SupervisorState::init;
};

template <class S>
class Cycle {
 public:
  using Controller = control::CollaborativeController<S>;
  using Inputs = typename Controller::Inputs;
  using Outputs = typename Controller::Outputs;

  Cycle(Controller& controller, const control::ControllerParameters<S>& parameters) noexcept
      : controller_(controller),
        clamp_(safety_.torque_rate_limit, parameters.period),
        supervisor_(safety_.supervisor) {}

  // out.tau_robot: the torques as the drives would receive them (clamped).
  CycleResult step(const Inputs& in, Outputs& out) noexcept {
    controller_.hold_references(supervisor_.references_held());
    controller_.follow_own_hands(supervisor_.references_follow_robot());
    controller_.release_person_grasps(supervisor_.person_grasps_released());
    controller_.lower_references(supervisor_.lowering());
    CycleResult r;
    r.tick = controller_.tick(in, out);
    r.torques_clamped = clamp_.apply(out.tau_robot);
    safety::CycleFacts f;
    f.drives_commanded = true;
    f.drives_enabled = true;
    f.inputs_ready = true;
    f.controller_active = true;
    f.tick_ok = r.tick == control::TickStatus::ok;
    f.outputs_finite = out.wrenches.allFinite() && std::isfinite(out.psi);
    f.torques_clamped = r.torques_clamped;
    f.references_consistent = supervisor_.person_grasps_released() ||
                              out.reference_discrepancy <= safety_.reference_tolerance;
    f.box_level = out.object_tilt <= safety_.box_tilt_tolerance;
    supervisor_.step(f);
    r.state = supervisor_.state();
    return r;
  }

 private:
  Controller& controller_;
  safety::SafetyParameters safety_;
  safety::TorqueClamp<typename S::Robot> clamp_;
  safety::Supervisor supervisor_;
};

}  // namespace ergolift::baremetal
