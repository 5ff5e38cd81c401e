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
#include <atomic>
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
#include "run_setup.hpp"
#include "ergolift/control/human_inputs.hpp"
#include "ergolift/platform/dds/human_state_reader.hpp"
#include "ergolift/platform/latency_histogram.hpp"
#include "ergolift/platform/periodic_clock.hpp"
#include "ergolift/platform/realtime_setup.hpp"
#include "ergolift/platform/socketcan_channels.hpp"
#include "ergolift/platform/udp_tunnel.hpp"

namespace ergolift::rt {
namespace {

std::atomic<bool> g_stop{false};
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

// What the cycles saw of the person's state: every cycle polls the hand-off once.
// Each new sample becomes the controller's person inputs (control::human_inputs: the shoes'
// wrenches carried to the soles), ready for the tick.
class HumanWatch {
 public:
  HumanWatch(const platform::dds::HumanStateBox& box, double max_age_s, const control::ShoeFrames& shoes)
      : monitor_(box, static_cast<std::int64_t>(max_age_s * 1e9)), max_age_s_(max_age_s), shoes_(shoes),
        inputs_(std::make_unique<control::ControllerInputs<S>>()),
        ws_(std::make_unique<rbd::Workspace<typename S::Human>>()) {}

  void poll() noexcept {
    timespec t{};
    ::clock_gettime(CLOCK_REALTIME, &t);  // the publisher stamps CLOCK_REALTIME
    const auto& v = monitor_.poll(static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec);
    using platform::dds::HumanStateStatus;
    if (v.status == HumanStateStatus::none) {
      ++cycles_without_;
      return;
    }
    if (v.is_new) {
      ++samples_;
      const control::HumanInputStatus status = control::human_inputs<S>(v.state, shoes_, *ws_, *inputs_);
      wrong_joints_ += status == control::HumanInputStatus::joint_count;
      without_shoes_ += status == control::HumanInputStatus::no_shoes;
      arrival_age_.add(v.age_ns);
    }
    stale_cycles_ += v.status == HumanStateStatus::stale;
  }

  void report(std::ostream& out, const platform::dds::HumanStateReader& reader) const {
    const auto& v = monitor_.view();
    const auto r = reader.statistics();
    std::uint64_t rejected = 0;
    for (auto n : r.rejected) rejected += n;
    out << "  person's state over DDS: " << samples_ << " samples in the cycles (" << r.received << " received, "
        << rejected << " rejected by the reader's checks, " << wrong_joints_ << " with a joint count other than "
        << S::Human::n_joints << ", " << without_shoes_ << " without shoe data); age on reaching a cycle p50 " << arrival_age_.quantile_us(0.5) / 1e3
        << " ms, p99 " << arrival_age_.quantile_us(0.99) / 1e3 << " ms, max "
        << static_cast<double>(arrival_age_.max_ns()) / 1e6 << " ms; "
        << stale_cycles_ << " cycles on a state older than " << max_age_s_ * 1e3 << " ms, " << cycles_without_
        << " before the first; " << v.missed_total << " sequence numbers skipped, " << v.restarts
        << " publisher restarts\n";
  }

 private:
  platform::dds::HumanStateMonitor monitor_;
  double max_age_s_;
  control::ShoeFrames shoes_;
  std::unique_ptr<control::ControllerInputs<S>> inputs_;  // the person's part: the newest sample's
  std::unique_ptr<rbd::Workspace<typename S::Human>> ws_;
  std::uint64_t samples_ = 0, wrong_joints_ = 0, without_shoes_ = 0, stale_cycles_ = 0, cycles_without_ = 0;
  // Publisher to the first cycle that sees the sample: 10 µs buckets, to 10 ms.
  platform::LatencyHistogram<10'000> arrival_age_;
};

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
    std::size_t in_fault = 0;
    for (std::size_t j = 0; j < drives.joint_count(); ++j)
      in_fault += drives.master().joint(j).status == can::JointStatus::fault;
    s.fault_cycles += in_fault > 0;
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
  std::cout << ", " << s.fault_cycles << " cycles with a drive in fault\n"
            << "  overruns " << c.overruns << " (" << c.missed_deadlines << " deadlines missed); wake-up latency p50 "
            << c.wake_up.quantile_us(0.5) << " us, p99 " << c.wake_up.quantile_us(0.99) << " us, max "
            << static_cast<double>(c.wake_up.max_ns()) / 1e3 << " us; longest cycle " << static_cast<double>(s.work_max_ns) / 1e3
            << " us; " << events.dropped() << " events dropped\n";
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
  if (!configure(o, o.references, *computer, drives, &loop)) return 1;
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
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);

  EventLogger events(computer->drives());
  // After the logger thread exists: the loop thread alone takes the FIFO priority and the CPU.
  if (!acquire(o)) return 1;
  platform::PeriodicClock clock(static_cast<std::int64_t>(period_s * 1e9 + 0.5));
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
