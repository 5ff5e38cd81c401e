#pragma once
// The stepper of the closed loop (closed_loop.hpp): one control period of the world
// (world.hpp), the robot's drives and the controller. The controller runs in this process
// on the world's joints, or on the robot computer behind its CAN stack
// (robot_computer_link.hpp, `--drives memory|udp`), whose drives apply the torques, or,
// with `--realtime`, on a robot computer on its own clock (realtime_robot_link.hpp), the
// world paced at wall-clock time.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ergolift/platform/drives_config.hpp"
#include "ergolift/safety/torque_clamp.hpp"
#include "ergolift/sim/closed_loop_setup.hpp"
#include "ergolift/sim/realtime_robot_link.hpp"
#include "ergolift/sim/robot_computer_link.hpp"
#include "ergolift/sim/simulation.hpp"
#include "ergolift/sim/world.hpp"

namespace ergolift::sim {

template <class S>
class ClosedLoopStepper {
 public:
  using Inputs = control::ControllerInputs<S>;
  using Outputs = control::ControllerOutputs<S>;

  struct Period {
    control::TickStatus status;
    double tick_ms;  // the controller's compute time
  };

  // The world starts from `init`; the controller is configured with `params` (its period is
  // the world's step).
  ClosedLoopStepper(const ClosedLoopSetup<S>& setup, const control::ControllerParameters<S>& params,
                    const WorldInitialState& init)
      : world_(setup.scenario, setup.irs, init, world_options(setup.opt, params.period)),
        controller_(std::make_unique<control::CollaborativeController<S>>()),
        period_ns_(std::llround(params.period * 1e9)) {
    if (controller_->configure(params) != control::ControllerStatus::ok)
      throw std::runtime_error(setup.opt.scenario + ": the controller rejected the parameters");
  }

  World& world() { return world_; }
  const World& world() const { return world_; }

  // With `--drives memory|udp`, the robot's joints are read from and commanded to the world
  // through the robot computer's CAN stack with the scenario's drives section.
  void connect_drives(const SimOptions& opt, const std::vector<Eigen::VectorXd>& postures,
                      const control::ControllerParameters<S>& params, const safety::SafetyParameters& safety) {
    clamp_ = safety::TorqueClamp<typename S::Robot>(safety.torque_rate_limit, params.period);
    if (opt.drives == "none") {
      if (!opt.trace_dir.empty())
        throw ergolift::InputError("--record-trace: a trace records the robot computer's CAN traffic: use --drives memory");
      return;
    }
    if (opt.drives != "memory" && opt.drives.rfind("udp:", 0) != 0)
      throw ergolift::InputError("--drives: '" + opt.drives + "' is none, memory or udp:LOCAL:PEER");
    if (opt.drives != "memory" && opt.advancement_gain >= 0.0)
      throw ergolift::InputError("--advancement-gain: ergolift-rt runs with the scenario's gain; "
                                "change it in the scenario for --drives udp");
    const platform::DrivesConfigResult drives = platform::load_drives_config(opt.scenario);
    if (!drives.ok) throw ergolift::InputError(drives.error);
    if (opt.realtime) {
      if (opt.drives == "memory")
        throw ergolift::InputError("--realtime: the robot computer runs in another process: use --drives udp:LOCAL:PEER");
      realtime_ = std::make_unique<RealtimeRobotLink<S>>(opt.drives, opt.sensors, drives.config, period_ns_);
      start_timeout_s_ = opt.robot_computer_startup_ms * 1e-3;
      return;
    }
    RobotComputerLinkOptions lo;
    lo.drives = opt.drives;
    lo.sensors = opt.sensors;
    lo.trace_dir = opt.trace_dir;
    lo.trace_epoch_s = opt.trace_epoch_s;
    lo.references_joints.assign(S::Robot::joint_names.begin(), S::Robot::joint_names.end());
    lo.references = postures;
    lo.safety = safety;
    lo.timeout_ms = opt.robot_computer_timeout_ms;
    lo.startup_timeout_ms = opt.robot_computer_startup_ms;
    link_ = std::make_unique<RobotComputerLink<S>>(lo, drives.config, params);
  }

  // Control period k on `in`: the controller's tick, its torques to the motors and one world
  // step. A controller that stops (invalid input, not active) leaves the world unstepped.
  Period step(int k, const Inputs& in, Outputs& out) {
    if (realtime_) return step_realtime(k, in, out);
    // The robot computer's drives are enabled with the world held at its start.
    if (k == 0 && link_) link_->enable(in, can_time0_ns_, period_ns_);
    const std::int64_t now_ns = can_time0_ns_ + k * period_ns_;
    if (k == 0 && !link_ && controller_->activate(in, 0.0) != control::ControllerStatus::ok)
      throw std::runtime_error("the controller refused to activate on the initial scene");
    const auto c0 = std::chrono::steady_clock::now();
    control::TickStatus status = control::TickStatus::ok;
    if (link_) {
      status = link_->cycle(now_ns, period_ns_, in, out);
    } else {
      status = controller_->tick(in, out);
      clamp_.apply(out.tau_robot);  // as the robot computer does before its drives
    }
    const Period period{status,
                        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - c0).count()};
    // The robot computer's drives apply their torques whatever its tick did.
    if (!link_ && (status == control::TickStatus::invalid_input || status == control::TickStatus::not_active))
      return period;
    const Eigen::VectorXd tau = out.tau_robot;
    if (link_) {
      Eigen::VectorXd applied(tau.size());
      for (int j = 0; j < tau.size(); ++j) applied(j) = link_->applied_torque(static_cast<std::size_t>(j));
      world_.set_robot_torques(applied);
    } else {
      world_.set_robot_torques(tau);
    }
    world_.step();
    return period;
  }

  // Tells the robot computer that the run ended after `ticks` periods.
  void finish(int ticks) {
    if (link_) link_->finish(can_time0_ns_ + ticks * period_ns_);
    if (realtime_) realtime_->stop();
  }

  // --realtime: what runs once per period while the world is held for the robot computer.
  void on_held_period(std::function<void()> f) { held_ = std::move(f); }
  [[nodiscard]] const RealtimeRobotLink<S>* realtime() const noexcept { return realtime_.get(); }
  // The robot computer in the loop (--drives memory|udp), or null.
  [[nodiscard]] RobotComputerLink<S>* link() noexcept { return link_.get(); }
  // Ticks whose torques were clamped to the effort limits before the drives.
  [[nodiscard]] std::uint64_t torque_clamped_ticks() const noexcept {
    if (realtime_) return realtime_->statistics().clamped_reports;
    return link_ ? link_->clamped_ticks() : clamp_.clamped_ticks();
  }

 private:
  // A period on wall-clock time: the world held at its start until the robot computer's
  // controller runs, then the newest report and the drives' latched torques each period.
  Period step_realtime(int k, const Inputs& in, Outputs& out) {
    const Eigen::VectorXd s = in.q_robot.s;
    const Eigen::VectorXd s_dot = in.nu_robot.template tail<S::Robot::n_joints>();
    if (k == 0) {
      rt::StartPoses start;
      Eigen::VectorXd s_world, nu;
      world_.robot_state(start.p_IB_robot, start.R_IB_robot, s_world, nu);
      world_.object_state(start.p_IB_object, start.R_IB_object, nu);
      realtime_->enable(world_, s, start, held_, start_timeout_s_);
    }
    const control::TickStatus status = realtime_->cycle(world_, s, s_dot, out);
    out.status = status;
    Eigen::VectorXd applied(S::Robot::n_joints);
    for (int j = 0; j < applied.size(); ++j) applied(j) = realtime_->applied_torque(static_cast<std::size_t>(j));
    world_.set_robot_torques(applied);
    world_.step();
    return {status, static_cast<double>(out.timings.total_ns) * 1e-6};
  }

  static WorldOptions world_options(const SimOptions& opt, double dt) {
    WorldOptions wopt;
    wopt.timestep = dt;
    wopt.human_weld_solref[0] = opt.human_weld_timeconst;
    return wopt;
  }

  World world_;
  std::unique_ptr<control::CollaborativeController<S>> controller_;
  std::unique_ptr<RobotComputerLink<S>> link_;
  std::unique_ptr<RealtimeRobotLink<S>> realtime_;
  safety::TorqueClamp<typename S::Robot> clamp_;
  std::function<void()> held_;
  double start_timeout_s_ = 60.0;
  std::int64_t period_ns_;
  std::int64_t can_time0_ns_ = 0;  // advanced by the drives' enabling
};

}  // namespace ergolift::sim
