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
//     run:  the controller ticks on the sensors with the joints from the drives (activated
//           on the first run cycle), and its torques go out, each clamped to its drive's
//           effort limit (safety::TorqueClamp; the clamped joints counted).
// After configure(), cycle() allocates nothing, throws nothing and takes no lock.
#include <memory>
#include <string>
#include <vector>

#include "ergolift/control/io.hpp"
#include "ergolift/rt/cycle_messages.hpp"
#include "ergolift/rt/drive_bus.hpp"
#include "ergolift/safety/torque_clamp.hpp"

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
};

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
                 std::string& error, control::ClockFunction clock = nullptr) {
    const std::vector<std::string> joints(S::Robot::joint_names.begin(), S::Robot::joint_names.end());
    if (!drives_.configure(drives, joints, error)) return false;
    if (controller_->configure(p, clock) != control::ControllerStatus::ok) {
      error = drives.path + ": the controller rejected the scenario's parameters";
      return false;
    }
    return true;
  }

  CycleResult cycle(Phase phase, std::int64_t now_ns, const Inputs& sensors,
                    platform::Transport& t) noexcept {
    drives_.take(t);
    return step(phase, now_ns, sensors, t);
  }

  // cycle() for callers that took the frames themselves (drives().take()).
  CycleResult step(Phase phase, std::int64_t now_ns, const Inputs& sensors,
                   platform::Transport& t) noexcept {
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
      return r;
    }
    if (phase != Phase::run) return r;
    *in_ = sensors;
    for (int j = 0; j < S::Robot::n_joints; ++j) {
      in_->q_robot.s(j) = drives_.position(static_cast<std::size_t>(j));
      in_->nu_robot(6 + j) = drives_.velocity(static_cast<std::size_t>(j));
    }
    if (!active_) {
      if (controller_->activate(*in_, 0.0) != control::ControllerStatus::ok) {
        r.frames_sent = drives_.send(t, nullptr, now_ns);
        out_->status = control::TickStatus::not_active;
        return r;
      }
      active_ = true;
    }
    r.tick = controller_->tick(*in_, *out_);
    r.torques_clamped = clamp_.apply(out_->tau_robot);
    r.ready = true;
    r.frames_sent = drives_.send(t, out_->tau_robot.data(), now_ns);
    return r;
  }

  [[nodiscard]] DriveBus& drives() noexcept { return drives_; }
  [[nodiscard]] const Outputs& outputs() const noexcept { return *out_; }
  [[nodiscard]] const Inputs& inputs() const noexcept { return *in_; }  // as the tick saw them
  [[nodiscard]] bool active() const noexcept { return active_; }
  [[nodiscard]] Controller& controller() noexcept { return *controller_; }
  [[nodiscard]] const safety::TorqueClamp<typename S::Robot>& clamp() const noexcept { return clamp_; }

 private:
  DriveBus drives_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Inputs> in_;
  std::unique_ptr<Outputs> out_;
  safety::TorqueClamp<typename S::Robot> clamp_;
  bool active_ = false;
};

}  // namespace ergolift::rt
