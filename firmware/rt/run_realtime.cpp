// ergolift-rt run --clock realtime: the robot computer on its own clock. The loop thread
// wakes at the scenario's period (PeriodicClock: clock_nanosleep on absolute deadlines),
// on SCHED_FIFO with its memory locked and pinned to a CPU where permitted; the drives are
// on SocketCAN (or the UDP tunnel, on the receiver's clock). This stage of a bring-up
// enables every drive and holds it at zero torque (the robot on its gantry); the cycle
// does no I/O but the transport's: the master's events leave it through a bounded
// lock-free queue to a logger thread that prints them, and a full queue drops and counts.
// With --human dds the person's state arrives from `ergolift stream` over Cyclone DDS on the
// reader's own thread (HumanStateReader: checked for NaN and range there), and each cycle
// takes the newest sample through the seqlock hand-off (HumanStateMonitor), with its age
// and sequence.
// With --sensors udp:LOCAL:PEER the controller runs (run_controller): the base IMU and the
// feet's forces arrive there each period (from `ergolift sim --realtime`, or a robot's
// sensor bridge), the base and the box are the robot's own estimates
// (estimation::OwnEstimates), and each tick's report goes back on the same socket.
#include <array>
#include <atomic>
#include <cmath>
#include <ctime>
#include <optional>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include ERGOLIFT_RT_CONTROLLER_HEADER  // first: the controller is compiled once, in its library
#include ERGOLIFT_RT_DRIVES_HEADER
#include "event_logger.hpp"
#include "human_watch.hpp"
#include "sensors_link.hpp"
#include "run_setup.hpp"
#include "ergolift/estimation/own_estimates.hpp"
#include "ergolift/safety/supervisor.hpp"
#include "ergolift/platform/dds/human_state_reader.hpp"
#include "ergolift/platform/latency_histogram.hpp"
#include "ergolift/platform/periodic_clock.hpp"
#include "ergolift/platform/realtime_setup.hpp"
#include "ergolift/platform/socketcan_channels.hpp"
#include "ergolift/platform/udp_tunnel.hpp"

namespace ergolift::rt {
namespace {

std::atomic<bool> g_stop{false};
// The controller's timings (CLOCK_MONOTONIC).
std::uint64_t monotonic_ns() noexcept { return static_cast<std::uint64_t>(platform::PeriodicClock::now_ns()); }
extern "C" void on_stop_signal(int) { g_stop.store(true, std::memory_order_relaxed); }

// The drives' transport named by --can: nullptr after one line on stderr.
std::unique_ptr<platform::Transport> open_transport(const Options& o, const platform::DrivesConfig& drives) {
  std::string error;
  if (o.can.rfind("socketcan", 0) == 0) {
    std::string reason;
    if (!platform::SocketCanTransport::available(reason)) {
      std::cerr << "error: --can " << o.can << ": this kernel has no SocketCAN (" << reason << ")\n";
      return nullptr;
    }
    std::vector<platform::SocketCanChannel> channels;
    if (!platform::socketcan_channels(o.can, drives.buses, channels, error)) {
      std::cerr << "error: " << error << "\n";
      return nullptr;
    }
    auto t = platform::SocketCanTransport::open(channels, error);
    if (!t) std::cerr << "error: --can " << o.can << ": " << error << "\n";
    return t;
  }
  platform::UdpTunnelSettings ts;
  if (!platform::parse_udp_ports(o.can, ts.local_port, ts.peer_port)) {
    std::cerr << "error: --can '" << o.can << "' is neither socketcan[:LIST] nor udp:LOCAL_PORT:PEER_PORT\n";
    return nullptr;
  }
  ts.keep_sender_timestamps = false;  // the robot computer's clock
  for (const auto& b : drives.buses) ts.channels.push_back(b.kind);
  auto t = platform::UdpTunnel::open(ts, error);
  if (!t) std::cerr << "error: --can " << o.can << ": " << error << "\n";
  return t;
}

// The process's real-time setup: each item refused one warning line, or with --require-rt
// an error. False when required and refused.
bool acquire(const Options& o) {
  platform::RealtimeRequest request;
  request.fifo_priority = o.priority;
  request.cpu = o.cpu;
  request.require = o.require_rt;
  const platform::RealtimeGrant grant = platform::acquire_realtime(request);
  for (const auto& line : grant.refused) std::cerr << (grant.ok ? "warning: " : "error: --require-rt: ") << line << "\n";
  return grant.ok;
}

bool any_drive_in_fault(const DriveBus& drives) noexcept {
  for (std::size_t j = 0; j < drives.joint_count(); ++j)
    if (drives.master().joint(j).status == can::JointStatus::fault) return true;
  return false;
}

// The summary's clock line, for every stage.
void print_clock(std::ostream& out, const platform::ClockStatistics& c, std::int64_t work_max_ns, const EventLogger& events) {
  out << "  overruns " << c.overruns << " (" << c.missed_deadlines << " deadlines missed); wake-up latency p50 "
      << c.wake_up.quantile_us(0.5) << " us, p99 " << c.wake_up.quantile_us(0.99) << " us, max "
      << static_cast<double>(c.wake_up.max_ns()) / 1e3 << " us; longest cycle " << static_cast<double>(work_max_ns) / 1e3
      << " us; " << events.dropped() << " events dropped\n";
}

struct HoldSummary {
  std::uint64_t cycles = 0;
  long enabled_at = -1;        // the first cycle with every drive enabled and fresh
  std::uint64_t not_ready_after_enable = 0;  // cycles that lost it again
  std::uint64_t fault_cycles = 0;
  std::int64_t work_max_ns = 0;  // the longest cycle, from its deadline to the end of its work
};

// The loop: on each deadline the drives' answers in, the master updated, zero torques and
// SYNC out. Allocation-free after the first cycle.
HoldSummary hold_drives(const Options& o, DriveBus& drives, platform::Transport& t, platform::PeriodicClock& clock,
                        EventLogger& events, HumanWatch* human) {
  HoldSummary s;
  clock.start();
  while (!g_stop.load(std::memory_order_relaxed) && (o.cycles == 0 || s.cycles < static_cast<std::uint64_t>(o.cycles))) {
    const std::int64_t now = clock.wait();
    if (human != nullptr) human->poll();
    drives.receive(t, now);
    const bool ready = drives.ready();
    if (ready && s.enabled_at < 0) s.enabled_at = static_cast<long>(s.cycles);
    s.not_ready_after_enable += !ready && s.enabled_at >= 0;
    s.fault_cycles += any_drive_in_fault(drives);
    (void)drives.send(t, nullptr, now);
    events.collect(drives, s.cycles);
    const std::int64_t work = platform::PeriodicClock::now_ns() - now;
    if (work > s.work_max_ns) s.work_max_ns = work;
    ++s.cycles;
  }
  return s;
}

void report(const Options& o, const HoldSummary& s, const platform::ClockStatistics& c, const EventLogger& events,
            double period_s) {
  std::cout << "ergolift-rt run --clock realtime: " << s.cycles << " cycles of " << period_s * 1e3 << " ms over "
            << o.can << "; drives ";
  if (s.enabled_at >= 0)
    std::cout << "enabled at cycle " << s.enabled_at << " (" << s.not_ready_after_enable << " cycles not ready since)";
  else
    std::cout << "not all enabled";
  std::cout << ", " << s.fault_cycles << " cycles with a drive in fault\n";
  print_clock(std::cout, c, s.work_max_ns, events);
}


// A quarter of a second of the stream's 100 Hz.
constexpr std::uint64_t kPersonSamplesBeforeStart = 25;

struct RunSummary {
  std::uint64_t cycles = 0;
  long enabled_at = -1, active_at = -1;  // drives enabled; the controller's first tick
  std::uint64_t ticks = 0, failed_ticks = 0, longest_failure_streak = 0;
  std::uint64_t fault_cycles = 0;
  std::int64_t work_max_ns = 0, tick_max_ns = 0;
  std::uint64_t clamped_ticks = 0;  // ticks with a torque clamped to its effort limit
  bool activation_refused = false;
  safety::TransitionLog transitions;
  safety::SupervisorState final_state = safety::SupervisorState::init;
};

// The controller on the robot's own estimates: the drives' joints, the base from the IMU
// and the stance foot, the person from DDS registered to the world at the grasp, the box
// from both agents' hands. Zero torques until every drive is enabled, the first IMU sample
// and the start's localization are in (and, with --human dds, the first usable person
// sample); then the estimators start there, the controller activates and ticks every cycle.
// Allocation-free after the first cycle.
RunSummary run_controller(const Options& o, Computer& computer, platform::Transport& t, platform::PeriodicClock& clock,
                          EventLogger& events, HumanWatch& human, SensorsLink& sensors, const LoopSettings& loop) {
  RunSummary s;
  auto in = std::make_unique<control::ControllerInputs<S>>();
  auto estimates = std::make_unique<estimation::OwnEstimates<S>>();
  auto report = std::make_unique<Report<S>>();
  DriveBus& drives = computer.drives();
  std::uint64_t streak = 0;
  std::int64_t t0 = 0;
  rt::CycleContext context;
  std::uint64_t overruns_before = 0;
  clock.start();
  while (!g_stop.load(std::memory_order_relaxed) && !sensors.stop_requested() &&
         (o.cycles == 0 || s.cycles < static_cast<std::uint64_t>(o.cycles))) {
    const std::int64_t now = clock.wait();
    human.poll();
    sensors.poll();
    drives.receive(t, now);
    const bool ready = drives.ready();
    if (ready && s.enabled_at < 0) s.enabled_at = static_cast<long>(s.cycles);
    s.fault_cycles += any_drive_in_fault(drives);
    // The person's estimate must have settled before the grasp registers the suit's frame
    // to the world: the stream's first estimates start from a standing guess and converge
    // over its first frames.
    const bool inputs_ready =
        sensors.has_imu() && sensors.has_start() && human.usable_samples() >= kPersonSamplesBeforeStart;
    context.inputs_ready = inputs_ready;
    context.person_fresh = human.fresh();
    context.overrun = clock.statistics().overruns != overruns_before;
    overruns_before = clock.statistics().overruns;
    if (s.active_at < 0 && !(ready && inputs_ready && !s.activation_refused)) {
      (void)drives.send(t, nullptr, now);
      computer.supervise_idle(context);
    } else {
      for (int j = 0; j < S::Robot::n_joints; ++j) {
        in->q_robot.s(j) = drives.position(static_cast<std::size_t>(j));
        in->nu_robot(6 + j) = drives.velocity(static_cast<std::size_t>(j));
      }
      {
        const auto& person = human.inputs();
        in->q_human = person.q_human;
        in->nu_human = person.nu_human;
        in->shoe_wrenches = person.shoe_wrenches;
        in->human_momentum_rate = person.human_momentum_rate;
        in->human_timestamp = person.human_timestamp;
      }
      const RobotSensors& imu = sensors.imu();
      const std::array<double, 2> fz{imu.foot_normal_force(0), imu.foot_normal_force(1)};
      if (s.active_at < 0) {
        t0 = now;
        in->q_robot.p_IB = sensors.start().p_IB_robot;
        in->q_object.p_IB = sensors.start().p_IB_object;
        in->q_object.R_IB = sensors.start().R_IB_object;
        estimates->reset(*in, imu.R_IB, loop.object_estimate_robot_weight, static_cast<double>(clock.period_ns()) * 1e-9,
                         loop.human_state_time_constant_s);
        s.active_at = static_cast<long>(s.cycles);
      }
      in->time = static_cast<double>(now - t0) * 1e-9;
      // The person carried forward by the time since their sample reached the loop, at most
      // the scenario's age limit (older samples are counted stale).
      const double person_age =
          std::min(static_cast<double>(human.cycles_since_new()) * clock.period_ns() * 1e-9, loop.human_state_max_age_s);
      estimates->update(imu.R_IB, imu.omega_B, fz, person_age, *in);
      const CycleResult r = computer.step(Phase::run, now, *in, t, context);
      if (!computer.active()) {
        s.activation_refused = true;
        s.active_at = -1;
      } else {
        ++s.ticks;
        const bool ok = r.tick == control::TickStatus::ok;
        s.failed_ticks += !ok;
        streak = ok ? 0 : streak + 1;
        if (streak > s.longest_failure_streak) s.longest_failure_streak = streak;
        const auto tick_ns = static_cast<std::int64_t>(computer.outputs().timings.total_ns);
        if (tick_ns > s.tick_max_ns) s.tick_max_ns = tick_ns;
        report->from_outputs(computer.outputs());
        report->out.status = r.tick;
        report->drive_conditions = r.drive_conditions;
        report->drives_in_fault = r.drives_in_fault;
        report->torques_clamped = r.torques_clamped;
        sensors.send_report(*report, s.cycles, now);
      }
    }
    events.collect(drives, s.cycles);
    const std::int64_t work = platform::PeriodicClock::now_ns() - now;
    if (work > s.work_max_ns) s.work_max_ns = work;
    ++s.cycles;
  }
  s.clamped_ticks = computer.clamp().clamped_ticks();
  s.transitions = computer.transitions();
  s.final_state = computer.supervisor().state();
  return s;
}

void report(const Options& o, const RunSummary& s, const platform::ClockStatistics& c, const EventLogger& events,
            const SensorsLink& sensors, double period_s) {
  std::cout << "ergolift-rt run --clock realtime: " << s.cycles << " cycles of " << period_s * 1e3 << " ms over "
            << o.can << "; drives " << (s.enabled_at >= 0 ? "enabled at cycle " + std::to_string(s.enabled_at) : std::string("not all enabled"))
            << "; controller " << (s.active_at >= 0 ? "active from cycle " + std::to_string(s.active_at) : std::string(s.activation_refused ? "refused to activate" : "never active"))
            << ", " << s.ticks << " ticks, " << s.failed_ticks << " failed (longest streak " << s.longest_failure_streak
            << "), longest tick " << static_cast<double>(s.tick_max_ns) / 1e3 << " us, " << s.clamped_ticks
            << " with a torque clamped to its limit; " << s.fault_cycles
            << " cycles with a drive in fault\n";
  print_clock(std::cout, c, s.work_max_ns, events);
  std::cout << "  supervisor: ";
  for (std::size_t i = 0; i < s.transitions.size(); ++i) {
    const auto& e = s.transitions[i];
    std::cout << (i ? "; " : "") << safety::to_string(e.transition.from) << " -> " << safety::to_string(e.transition.to)
              << " at cycle " << e.cycle << " (" << safety::to_string(e.transition.cause) << ")";
  }
  if (s.transitions.dropped() > 0) std::cout << "; " << s.transitions.dropped() << " more";
  std::cout << "; final state " << safety::to_string(s.final_state) << "\n";
  std::cout << "  robot sensors: " << sensors.imu_samples() << " IMU samples, " << sensors.rejected()
            << " datagrams rejected, " << sensors.reports_dropped() << " reports dropped\n";
}

}  // namespace

int run_realtime(const Options& o) {
  if (o.references.empty()) {
    std::cerr << "ergolift-rt run: --clock realtime needs --references FILE\n";
    return 2;
  }
  auto computer = std::make_unique<Computer>();
  platform::DrivesConfig drives;
  LoopSettings loop;
  if (!configure(o, o.references, *computer, drives, &loop, &monotonic_ns)) return 1;
  const double period_s = loop.period_s;
  std::unique_ptr<platform::Transport> transport = open_transport(o, drives);
  if (!transport) return 1;
  // The person's state: the reader's thread exists before the loop takes its priority.
  auto box = std::make_unique<platform::dds::HumanStateBox>();
  std::unique_ptr<platform::dds::HumanStateReader> reader;
  std::optional<HumanWatch> human;
  if (o.human == "dds") {
    try {
      reader = std::make_unique<platform::dds::HumanStateReader>(*box);
    } catch (const std::exception& e) {
      std::cerr << "error: --human dds: " << e.what() << "\n";
      return 1;
    }
    control::ShoeFrames shoes;
    if (!control::find_shoe_frames<S>(control::kDefaultShoeFrames, shoes)) {
      std::cerr << "error: --human dds: the scenario's person has no shoe force-torque frames "
                   "l_shoe_front_ft, l_shoe_rear_ft, r_shoe_front_ft, r_shoe_rear_ft on its feet\n";
      return 1;
    }
    human.emplace(*box, loop.human_state_max_age_s, shoes);
  }
  // The robot's own sensors (--sensors): with them the controller runs, without them the
  // drives are held at zero torque (bring-up).
  std::unique_ptr<SensorsLink> sensors;
  if (!o.sensors.empty() && o.human != "dds") {
    std::cerr << "ergolift-rt run: --sensors runs the controller, which needs the person's state: add --human dds\n";
    return 2;
  }
  if (!o.sensors.empty()) {
    std::string error;
    sensors = SensorsLink::open(o.sensors, error);
    if (!sensors) {
      std::cerr << "error: " << error << "\n";
      return 1;
    }
  }
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);

  EventLogger events(computer->drives());
  // After the logger thread exists: the loop thread alone takes the FIFO priority and the CPU.
  if (!acquire(o)) return 1;
  platform::PeriodicClock clock(static_cast<std::int64_t>(period_s * 1e9 + 0.5));
  if (sensors) {
    const RunSummary s = run_controller(o, *computer, *transport, clock, events, *human, *sensors, loop);
    events.finish();
    report(o, s, clock.statistics(), events, *sensors, period_s);
    if (human) human->report(std::cout, *reader);
    if (s.active_at < 0) {
      std::cerr << "error: the controller " << (s.activation_refused ? "refused to activate on the estimated scene" : "never became active")
                << (s.enabled_at < 0 ? " (the drives did not all enable)" : sensors->has_imu() ? "" : " (no IMU sample on --sensors)")
                << "\n";
      return 1;
    }
    return 0;
  }
  const HoldSummary s = hold_drives(o, computer->drives(), *transport, clock, events, human ? &*human : nullptr);
  events.finish();
  report(o, s, clock.statistics(), events, period_s);
  if (human) human->report(std::cout, *reader);
  if (s.enabled_at < 0) {
    std::cerr << "error: --can " << o.can << ": the drives did not all enable in " << s.cycles << " cycles\n";
    return 1;
  }
  return 0;
}

}  // namespace ergolift::rt
