#pragma once
// What the robot computer does in one control cycle, for a generated scenario S: the drives
// (drive_bus.hpp) and the collaborative controller. ergolift-rt runs it on its transports
// (run.cpp); `ergolift sim --drives memory` runs it in-process on an in-memory bus.
// Include S's generated controller header before this one.
//
//   cycle(phase, now, sensors, t):
//     the master takes the waiting frames and updates;
//     hold: zero torques until every drive is enabled with fresh feedback (then ready,
//           and nothing is sent: the next cycle, at the same time, is the first run cycle);
//     run:  the joints from the drives, each checked against its velocity (a spike replaced
//           by the prediction: safety::EncoderCheck), the person's data checked (an invalid
//           sample replaced by the last valid one: safety::PersonCheck); the controller
//           ticks on them (activated on the first run cycle) as the supervisor's state asks
//           (references held outside collaborate, the person's grasps released in
//           hold_alone, the references lowered in controlled_lower), and its torques go out, each clamped to its drive's effort limit
//           and its rate limit (safety::TorqueClamp; the clamped joints counted);
//     then the supervisor steps on the cycle's facts (safety/supervisor.hpp; among them
//     the references' distance from the box and the box's tilt, from the tick); its
//     transitions are kept in a fixed log for the caller to report.
// After configure(), cycle() allocates nothing, throws nothing and takes no lock.
#include <memory>
#include <string>
#include <vector>

#include "ergolift/control/io.hpp"
#include "ergolift/rt/cycle_messages.hpp"
#include "ergolift/rt/drive_bus.hpp"
#include "ergolift/safety/encoder_check.hpp"
#include "ergolift/safety/person_check.hpp"
#include "ergolift/safety/realtime_scope.hpp"
#include "ergolift/safety/safety_parameters.hpp"
#include "ergolift/safety/supervisor.hpp"
#include "ergolift/safety/torque_clamp.hpp"
#include "ergolift/safety/transition_log.hpp"

namespace ergolift::rt {

struct CycleResult {
  bool ready = false;  // the drives are enabled (hold) or the controller ran (run)
  control::TickStatus tick = control::TickStatus::not_active;
  std::size_t frames_sent = 0;
  // The drives' state for the supervisor: every joint's can::condition bits or-ed, and how
  // many joints are in JointStatus::fault.
  std::uint16_t drive_conditions = 0;
  int drives_in_fault = 0;
  int torques_clamped = 0;  // joints whose command was clamped to the effort limit this cycle
  int encoders_replaced = 0;  // joints whose position the encoder check replaced
  bool person_valid = true, person_loaded = true;
  safety::Transition transition;  // the supervisor's, at the end of the cycle
};

// What only the loop knows about a cycle.
struct CycleContext {
  bool inputs_ready = true;   // the robot's sensors and the person's data are in
  bool person_fresh = true;   // the person's newest sample is within its age limit
  bool overrun = false;       // the last cycle's work ended past this cycle's deadline
};

// A drive the loop cannot count on any more: its fault, an emergency, its heartbeat lost or
// its bus off. Missing feedback alone is the supervisor's feedback watch (it may come back).
inline constexpr std::uint16_t kDriveLostConditions = can::condition::drive_fault | can::condition::emergency |
                                                      can::condition::heartbeat_lost | can::condition::bus_off;

template <class S>
class RobotComputer {
 public:
  using Controller = control::CollaborativeController<S>;
  using Inputs = control::ControllerInputs<S>;
  using Outputs = control::ControllerOutputs<S>;

  RobotComputer()
      : controller_(std::make_unique<Controller>()),
        in_(std::make_unique<Inputs>()),
        out_(std::make_unique<Outputs>()) {}

  // Setup. False and a one-line error.
  bool configure(const platform::DrivesConfig& drives, const control::ControllerParameters<S>& p,
                 std::string& error, control::ClockFunction clock = nullptr,
                 const safety::SafetyParameters& safety = {}) {
    const std::vector<std::string> joints(S::Robot::joint_names.begin(), S::Robot::joint_names.end());
    if (!drives_.configure(drives, joints, error)) return false;
    supervisor_ = safety::Supervisor(safety.supervisor);
    person_check_ = safety::PersonCheck<S>(safety.person);
    encoder_check_ = safety::EncoderCheck<S::Robot::n_joints>(safety.encoder_tolerance);
    clamp_ = safety::TorqueClamp<typename S::Robot>(safety.torque_rate_limit, p.period);
    reference_tolerance_ = safety.reference_tolerance;
    box_tilt_tolerance_ = safety.box_tilt_tolerance;
    if (controller_->configure(p, clock) != control::ControllerStatus::ok) {
      error = drives.path + ": the controller rejected the scenario's parameters";
      return false;
    }
    return true;
  }

  CycleResult cycle(Phase phase, std::int64_t now_ns, const Inputs& sensors, platform::Transport& t,
                    const CycleContext& context = {}) noexcept {
    drives_.take(t);
    return step(phase, now_ns, sensors, t, context);
  }

  // cycle() for callers that took the frames themselves (drives().take()).
  CycleResult step(Phase phase, std::int64_t now_ns, const Inputs& sensors, platform::Transport& t,
                   const CycleContext& context = {}) noexcept ERGOLIFT_NONBLOCKING {
    const safety::RealtimeScope realtime;
    drives_.update(now_ns);
    CycleResult r;
    for (std::size_t j = 0; j < drives_.joint_count(); ++j) {
      const can::JointFeedback& f = drives_.master().joint(j);
      r.drive_conditions |= f.conditions;
      r.drives_in_fault += f.status == can::JointStatus::fault;
    }
    if (phase == Phase::hold) {
      r.ready = drives_.ready();
      if (!r.ready) r.frames_sent = drives_.send(t, nullptr, now_ns);
      supervise(r, context);
      return r;
    }
    if (phase != Phase::run) return r;
    *in_ = sensors;
    // A joint on a bus that is off has no feedback: its last reading stays, and its drive,
    // hearing no master, holds it there (simulated_drive.hpp). Its last velocity is stale:
    // integrated by the encoder check it would move the joint in the model for good (it did:
    // 10,799 readings replaced in one lift) while the real one stands. Held, it is at rest.
    typename safety::EncoderCheck<S::Robot::n_joints>::Joints s, s_dot;
    for (int j = 0; j < S::Robot::n_joints; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const bool off = (drives_.master().joint(jj).conditions & can::condition::bus_off) != 0;
      s(j) = drives_.position(jj);
      s_dot(j) = off ? 0.0 : drives_.velocity(jj);
    }
    r.encoders_replaced = encoder_check_.apply(s, s_dot, last_now_ns_ > 0 ? static_cast<double>(now_ns - last_now_ns_) * 1e-9 : 0.0);
    last_now_ns_ = now_ns;
    in_->q_robot.s = s;
    in_->nu_robot.template tail<S::Robot::n_joints>() = s_dot;
    const auto person = person_check_.apply(*in_);
    r.person_valid = person.valid;
    r.person_loaded = person.loaded;
    if (!active_) {
      if (controller_->activate(*in_, 0.0) != control::ControllerStatus::ok) {
        r.frames_sent = drives_.send(t, nullptr, now_ns);
        out_->status = control::TickStatus::not_active;
        supervise(r, context);
        return r;
      }
      active_ = true;
    }
    controller_->hold_references(supervisor_.references_held());
    controller_->follow_own_hands(supervisor_.references_follow_robot());
    controller_->release_person_grasps(supervisor_.person_grasps_released());
    controller_->lower_references(supervisor_.lowering());
    r.tick = controller_->tick(*in_, *out_);
    r.torques_clamped = clamp_.apply(out_->tau_robot);
    r.ready = true;
    r.frames_sent = drives_.send(t, out_->tau_robot.data(), now_ns);
    supervise(r, context);
    return r;
  }

  [[nodiscard]] DriveBus& drives() noexcept { return drives_; }
  [[nodiscard]] const Outputs& outputs() const noexcept { return *out_; }
  [[nodiscard]] const Inputs& inputs() const noexcept { return *in_; }  // as the tick saw them
  [[nodiscard]] bool active() const noexcept { return active_; }
  [[nodiscard]] Controller& controller() noexcept { return *controller_; }
  [[nodiscard]] const safety::TorqueClamp<typename S::Robot>& clamp() const noexcept { return clamp_; }
  // The supervisor's step of a cycle in which the caller drove the drives itself (its own
  // hold before the controller runs).
  void supervise_idle(const CycleContext& context) noexcept {
    CycleResult r;
    supervise(r, context);
  }
  [[nodiscard]] const safety::Supervisor& supervisor() const noexcept { return supervisor_; }
  [[nodiscard]] const safety::TransitionLog& transitions() const noexcept { return transitions_; }
  [[nodiscard]] const safety::EncoderCheck<S::Robot::n_joints>& encoder_check() const noexcept { return encoder_check_; }

 private:
  // The supervisor on the cycle's facts; its transition into r and the log.
  void supervise(CycleResult& r, const CycleContext& context) noexcept {
    safety::CycleFacts f;
    f.drives_commanded = true;  // the master walks every drive to operation enabled
    f.drives_enabled = drives_.ready();
    bool lost = false;
    for (std::size_t j = 0; j < drives_.joint_count(); ++j)
      lost = lost || (drives_.master().joint(j).conditions & kDriveLostConditions) != 0;
    f.drive_fault = lost;
    f.inputs_ready = context.inputs_ready;
    f.controller_active = active_;
    f.person_ok = context.person_fresh;
    f.person_valid = r.person_valid;
    f.person_loaded = r.person_loaded;
    f.tick_ok = !active_ || r.tick == control::TickStatus::ok;
    f.outputs_finite = !active_ || (out_->wrenches.allFinite() && std::isfinite(out_->psi));
    f.torques_clamped = r.torques_clamped;
    f.overrun = context.overrun;
    f.encoders_implausible = r.encoders_replaced;
    // The references are the person's hands; once the person let go they say nothing.
    f.references_consistent = !active_ || supervisor_.person_grasps_released() ||
                              out_->reference_discrepancy <= reference_tolerance_;
    f.box_level = !active_ || out_->object_tilt <= box_tilt_tolerance_;
    r.transition = supervisor_.step(f);
    if (r.transition.changed) transitions_.add(cycle_, r.transition);
    ++cycle_;
  }

  DriveBus drives_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Inputs> in_;
  std::unique_ptr<Outputs> out_;
  safety::TorqueClamp<typename S::Robot> clamp_;
  safety::Supervisor supervisor_;
  safety::PersonCheck<S> person_check_;
  safety::EncoderCheck<S::Robot::n_joints> encoder_check_;
  safety::TransitionLog transitions_;
  std::uint64_t cycle_ = 0;
  std::int64_t last_now_ns_ = 0;
  double reference_tolerance_ = scenario::defaults::reference_tolerance[0];
  double box_tilt_tolerance_ = scenario::defaults::box_tilt_tolerance[0];
  bool active_ = false;
};

}  // namespace ergolift::rt
