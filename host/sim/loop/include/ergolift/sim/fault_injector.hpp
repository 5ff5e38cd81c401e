#pragma once
// The faults of `--inject` (fault_injection.hpp) applied to a closed-loop run as their
// times come: to the world (a hand letting go, the box's mass), to the robot computer's
// inputs (the person's data stopping or NaN) and to the robot computer's side of the loop
// (the CAN bus, the drives, the QP, the encoders, its clock), through
// RobotComputerLink's fault hooks.
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/input_error.hpp"
#include "ergolift/sim/fault_injection.hpp"
#include "ergolift/sim/robot_computer_link.hpp"
#include "ergolift/sim/world.hpp"

namespace ergolift::sim {

template <class S>
class FaultInjector {
 public:
  using Inputs = control::ControllerInputs<S>;

  // `person_max_age`: the scenario's human_state_max_age (s), beyond which a stopped
  // person's data counts stale. Throws ergolift::InputError for a bus or joint not in the
  // scenario, or faults without the robot computer in the loop.
  FaultInjector(std::vector<Fault> faults, RobotComputerLink<S>* link, double person_max_age, double dt)
      : faults_(std::move(faults)), link_(link), max_age_(person_max_age), dt_(dt), done_(faults_.size(), false) {
    if (!faults_.empty() && link_ == nullptr)
      throw ergolift::InputError("--inject: faults are injected with the robot computer in the loop: use --drives memory");
    for (const Fault& f : faults_) {
      // Over udp the robot computer runs in its own process: only its inputs can be faulted.
      if ((f.kind == FaultKind::peer_garbage) != link_->over_udp())
        throw ergolift::InputError("--inject: '" + f.text + "': " +
                                   (link_->over_udp() ? "with --drives udp only peer_garbage is injected (the rest: --drives memory)"
                                                      : "peer_garbage is injected with --drives udp"));
      const bool bus = f.kind == FaultKind::bus_off || (f.kind == FaultKind::can_burst && !f.target.empty());
      if (bus && link_->bus_index(f.target) < 0)
        throw ergolift::InputError("--inject: '" + f.text + "': '" + f.target + "' is not a bus of the scenario's drives");
      const bool joint = f.kind == FaultKind::heartbeat_lost || f.kind == FaultKind::emcy || f.kind == FaultKind::encoder_spike;
      if (joint && joint_index(f.target) < 0)
        throw ergolift::InputError("--inject: '" + f.text + "': '" + f.target + "' is not a driven joint of the robot");
    }
  }

  [[nodiscard]] bool empty() const noexcept { return faults_.empty(); }

  // Before the world is read at t: the world's faults and the ones on the robot computer's side.
  void before_tick(World& world, double t) {
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      const Fault& f = faults_[i];
      if (done_[i] || t + 0.5 * dt_ < f.time) continue;
      done_[i] = true;
      start(world, f, t);
    }
    if (qp_ticks_left_ > 0) {
      auto& c = link_->computer()->controller();
      c.solver().settings().max_iterations = 0;
      c.drop_warm_start();
      if (--qp_ticks_left_ == 0) restore_qp_ = true;
    } else if (restore_qp_) {
      link_->computer()->controller().solver().settings().max_iterations = saved_max_iterations_;
      restore_qp_ = false;
    }
  }

  // The controller's inputs as the robot computer receives them at t.
  void on_inputs(Inputs& in, double t) {
    if (t < stop_until_) {
      copy_person(*frozen_, in);
      link_->set_person_fresh(t - stop_from_ <= max_age_);
    } else {
      link_->set_person_fresh(true);
    }
    if (t < nan_until_) in.q_human.s(0) = std::numeric_limits<double>::quiet_NaN();
    if (t >= jump_from_ && (jump_until_ < 0.0 || t < jump_until_)) in.q_human.p_IB.x() += jump_;
  }

 private:
  static int joint_index(const std::string& name) {
    for (std::size_t j = 0; j < S::Robot::joint_names.size(); ++j)
      if (S::Robot::joint_names[j] == name) return static_cast<int>(j);
    return -1;
  }

  static void copy_person(const Inputs& from, Inputs& to) {
    to.q_human = from.q_human;
    to.nu_human = from.nu_human;
    to.shoe_wrenches = from.shoe_wrenches;
    to.human_momentum_rate = from.human_momentum_rate;
    to.human_timestamp = from.human_timestamp;
  }

  void start(World& world, const Fault& f, double t) {
    switch (f.kind) {
      case FaultKind::let_go: {
        int released = 0;
        for (int g = 0; g < static_cast<int>(world.grasps().size()) && released < f.value; ++g)
          if (!world.grasps()[static_cast<std::size_t>(g)].robot) {
            world.release_grasp(g);
            ++released;
          }
        break;
      }
      case FaultKind::person_stop:
        frozen_ = std::make_unique<Inputs>(link_->computer()->inputs());
        stop_from_ = t;
        stop_until_ = t + f.value;
        break;
      case FaultKind::person_nan:
        nan_until_ = t + f.value;
        break;
      case FaultKind::can_loss:
        link_->lossy()->set_loss(f.value);
        break;
      case FaultKind::can_burst:
        link_->lossy()->lose_bus(f.target.empty() ? 0 : link_->bus_index(f.target), static_cast<int>(f.value));
        break;
      case FaultKind::bus_off:
        link_->lossy()->bus_off(link_->bus_index(f.target));
        break;
      case FaultKind::heartbeat_lost:
        link_->simulated_drives().group().drives()[static_cast<std::size_t>(joint_index(f.target))].set_heartbeat_enabled(false);
        break;
      case FaultKind::emcy:
        // 0x2310: continuous over-current, a typical drive fault.
        link_->simulated_drives().inject_fault(static_cast<std::size_t>(joint_index(f.target)), 0x2310,
                                               std::llround(t * 1e9));
        break;
      case FaultKind::qp_infeasible:
        saved_max_iterations_ = link_->computer()->controller().solver().settings().max_iterations;
        qp_ticks_left_ = static_cast<int>(f.value);
        break;
      case FaultKind::encoder_spike:
        link_->spike_encoder(joint_index(f.target), f.value);
        break;
      case FaultKind::overrun:
        link_->skip_cycles(static_cast<int>(std::lround(f.value * 1e-3 / dt_)));
        break;
      case FaultKind::heavy_box:
        world.set_object_mass(f.value);
        break;
      case FaultKind::peer_garbage:
        link_->send_malformed(static_cast<int>(f.value));
        break;
      case FaultKind::ref_jump:
        jump_ = f.value;
        jump_from_ = t;
        jump_until_ = f.duration < 0.0 ? -1.0 : t + f.duration;
        break;
    }
  }

  std::vector<Fault> faults_;
  RobotComputerLink<S>* link_;
  double max_age_, dt_;
  std::vector<bool> done_;
  std::unique_ptr<Inputs> frozen_;
  double stop_from_ = 0.0, stop_until_ = -1.0, nan_until_ = -1.0;
  double jump_ = 0.0, jump_from_ = std::numeric_limits<double>::infinity(), jump_until_ = -1.0;
  int qp_ticks_left_ = 0, saved_max_iterations_ = 200;
  bool restore_qp_ = false;
};

}  // namespace ergolift::sim
