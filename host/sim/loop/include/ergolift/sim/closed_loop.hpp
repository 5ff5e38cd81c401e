#pragma once
// The closed loop of `ergolift sim` (simulation.hpp) for a generated scenario S: the world
// built from S's scenario file, the person driven by the motion, S's controller in the loop
// at its period. Include S's generated controller header before this one (the controller is
// compiled once, in its own library).
//
// Its parts, in the order the run builds them:
//   closed_loop_setup.hpp     the scenario, the scenes, the box's start and end, the robot's start
//   reference_sources.hpp     the person's path and the robot's reference postures
//   person_driver.hpp         the person's motion, hands and inverse dynamics at every tick
//   closed_loop_stepper.hpp   one control period of the world, the drives and the controller
//   sensor_model.hpp          the controller's inputs from the world and the person (noise)
//   person_broadcast.hpp      --realtime --human: the person over DDS to the robot computer
//   closed_loop_measures.hpp  the log samples, the failures and the report
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "ergolift/config/safety_config.hpp"
#include "ergolift/config/standing_scene.hpp"
#include "ergolift/sim/closed_loop_measures.hpp"
#include "ergolift/sim/closed_loop_setup.hpp"
#include "ergolift/sim/closed_loop_stepper.hpp"
#include "ergolift/sim/fault_injector.hpp"
#include "ergolift/sim/long_run.hpp"
#include "ergolift/sim/person_broadcast.hpp"
#include "ergolift/sim/person_driver.hpp"
#include "ergolift/sim/reference_sources.hpp"
#include "ergolift/sim/sensor_model.hpp"
#include "ergolift/sim/simulation.hpp"

namespace ergolift::sim {

// The robot computer's supervisor and checks (--drives memory), into the report. The run's
// first tick is the robot computer's first run cycle after the enabling cycles.
template <class S>
void supervisor_into_report(RobotComputerLink<S>& link, double dt, SimReport& report) {
  const auto& computer = *link.computer();
  const auto& log = computer.transitions();
  // Cycles before the first run cycle (the drives' enabling) have no time in the run.
  std::uint64_t first_run = 0;
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log[i].transition.to == safety::SupervisorState::hold && log[i].transition.cause == safety::SupervisorCause::started)
      first_run = log[i].cycle;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const auto& e = log[i];
    SupervisorEvent ev;
    ev.time = e.cycle >= first_run ? static_cast<double>(e.cycle - first_run) * dt : 0.0;
    ev.from = safety::to_string(e.transition.from);
    ev.to = safety::to_string(e.transition.to);
    ev.cause = safety::to_string(e.transition.cause);
    report.supervisor_events.push_back(ev);
  }
  report.supervisor_final_state = safety::to_string(computer.supervisor().state());
  report.encoder_readings_replaced = computer.encoder_check().replaced();
  report.torque_rate_max = computer.clamp().largest_step() / dt;
  report.torque_rate_limited_ticks = computer.clamp().rate_limited_ticks();
  if (link.lossy()) report.can_frames_lost = link.lossy()->lost();
}

template <class S>
struct ClosedLoop {
  using Robot = typename S::Robot;
  using Human = typename S::Human;

  // robot_arms, human_arms: the arm joints the standing scenes move (config::StandingScene).
  static SimReport run(const SimOptions& opt, std::vector<SimSample>* log,
                       const std::function<void(double, double, const SimSample&)>& progress,
                       const config::ArmJoints& robot_arms = config::find_arm_joints<S, Robot>(control::Agent::robot),
                       const config::ArmJoints& human_arms = config::find_arm_joints<S, Human>(control::Agent::human)) {
    const auto wall0 = std::chrono::steady_clock::now();
    const ClosedLoopSetup<S> setup(opt, robot_arms, human_arms);
    const std::vector<HumanPose> path = person_path(setup);
    std::unique_ptr<HumanMotion> motion = make_human_motion<S>(opt.motion, path);
    std::vector<PathMotion::Stop> cycle_stops;
    if (opt.motion.rfind("cycles:", 0) == 0) cycle_stops = dynamic_cast<const PathMotion&>(*motion).stops();
    const double duration = opt.duration > 0.0 ? opt.duration : motion->duration();
    const std::vector<Eigen::VectorXd> postures = robot_reference_postures(setup, path);
    control::ControllerParameters<S> params = config::controller_parameters<S>(setup.scenario, postures);
    if (opt.advancement_gain >= 0.0) params.advancement_gain = opt.advancement_gain;
    const double dt = params.period;

    // The world starts from the low scene, the person's grips at their hands.
    PersonDriver<S> person(std::move(motion), dt, opt.keep_hand_orientation);
    WorldInitialState init;
    init.p_robot = setup.q_robot_start.p_IB;
    init.R_robot = setup.q_robot_start.R_IB;
    init.s_robot = setup.q_robot_start.s;
    init.p_object = setup.p_box_low;
    init.R_object = setup.R_box_start;
    init.X_I_human_hand = person.tick().X_I_hands;
    ClosedLoopStepper<S> stepper(setup, params, init);
    write_robot_references<S>(opt.references_out, postures);
    // The person's DDS threads exist before the world's thread takes its real-time priority.
    std::unique_ptr<PersonBroadcast<S>> broadcast;
    if (opt.human != "none") broadcast = std::make_unique<PersonBroadcast<S>>(opt.human, opt.human_rate, dt);
    stepper.connect_drives(opt, postures, params,
                           config::safety_parameters(setup.scenario.parameters, setup.scenario.path + ": parameters."));

    if (broadcast) stepper.on_held_period([&] { broadcast->offer(person.tick(), 0.0, true); });
    FaultInjector<S> faults(parse_faults(opt.inject), stepper.link(),
                            setup.scenario.parameters.at("human_state_max_age").at(0), dt);

    auto in = std::make_unique<control::ControllerInputs<S>>();
    auto out = std::make_unique<control::ControllerOutputs<S>>();
    SensorModel<S> sensors(opt, setup.scenario.parameters.at("object_estimate_robot_weight").at(0));
    const int n_ticks = static_cast<int>(std::lround(duration / dt));
    std::unique_ptr<LongRunMeasures> long_run;
    if (!cycle_stops.empty()) long_run = std::make_unique<LongRunMeasures>(bottom_hold_ends(cycle_stops, dt), n_ticks, dt);
    ClosedLoopMeasures<S> measured(opt, dt, n_ticks, params.advancement_gain, setup.q_robot_start, postures.back(),
                                   path.front(), path.back(), stepper.world().robot_root_height());
    for (int k = 0; k < n_ticks; ++k) {
      const double t = k * dt;
      if (!faults.empty()) faults.before_tick(stepper.world(), t);
      const auto& at_t = person.drive(stepper.world(), t);
      sensors.read(stepper.world(), at_t, t, *in);
      if (!faults.empty()) faults.on_inputs(*in, t);
      measured.joint_limits(*in, t);
      if (broadcast) broadcast->offer(at_t, t);
      const auto period = stepper.step(k, *in, *out);
      if (!measured.controller_status(period.status, period.tick_ms, t)) break;
      // Measures of the state the step started from.
      const SimSample smp = measured.sample(k, t, period.status, *in, *out, stepper.world(), at_t);
      if (log && k % std::max(1, opt.log_every) == 0) log->push_back(smp);
      if (long_run && long_run->tick(k, period.tick_ms)) {
        const auto feet = stepper.world().robot_feet();
        const double* p_foot = stepper.world().data()->geom_xpos + 3 * feet.front().geom;
        long_run->sample(out->psi, smp.p_object[2], in->q_robot.s, Eigen::Vector3d(p_foot[0], p_foot[1], p_foot[2]));
      }
      if (progress && k % 100 == 0) progress(t, duration, smp);
      if (measured.failed(stepper.world(), *out, smp)) break;
    }
    stepper.finish(measured.report().ticks);
    SimReport report = measured.finish(wall0);
    sensors.fill(report);
    if (long_run) long_run->fill(report);
    if (const auto* link = stepper.realtime()) {
      report.realtime = true;
      const auto& c = link->clock_statistics();
      report.realtime_periods = link->statistics().periods;
      report.realtime_overruns = c.overruns;
      report.realtime_missed_deadlines = c.missed_deadlines;
      report.realtime_periods_without_report = link->statistics().periods_without_report;
      report.realtime_wake_up_p99_us = c.wake_up.quantile_us(0.99);
      report.realtime_wake_up_max_us = static_cast<double>(c.wake_up.max_ns()) * 1e-3;
    }
    if (broadcast) report.person_samples = broadcast->published();
    report.torque_clamped_ticks = stepper.torque_clamped_ticks();
    report.inject = opt.inject;
    if (auto* link = stepper.link(); link != nullptr && link->computer() != nullptr)
      supervisor_into_report(*link, dt, report);
    if (auto* link = stepper.link(); link != nullptr) report.peer_malformed_sent = link->malformed_sent();
    return report;
  }
};

}  // namespace ergolift::sim
