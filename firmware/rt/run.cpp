// ergolift-rt run: the robot computer's loop — the drives' master and the controller. In
// lockstep (--clock lockstep, the default; --clock realtime: run_realtime.cpp) on
//   --can udp:LOCAL:PEER   the UDP tunnel to `ergolift sim --drives udp:…`, in lockstep with
//                          the simulator's clock; the other sensors over --sensors udp:LOCAL:PEER;
//   --can replay:DIR       a hardware-in-loop trace (trace.hpp): the drives' frames and the
//                          sensors fed back cycle by cycle, the command frames compared with
//                          the recorded ones.
// --record FILE writes every frame the loop sent and received as a candump log.
// The drives, the contacts and the default parameters are compiled in (the generated
// scenario); --parameters FILE sets gains, weights and limits over them at start.
#include "run.hpp"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include ERGOLIFT_RT_CONTROLLER_HEADER  // first: the controller is compiled once, in its library
#include ERGOLIFT_RT_DRIVES_HEADER
#include "event_logger.hpp"
#include "run_setup.hpp"
#include "ergolift/platform/candump_log.hpp"
#include "ergolift/platform/udp_socket.hpp"
#include "ergolift/platform/udp_tunnel.hpp"
#include "ergolift/rt/robot_computer.hpp"
#include "ergolift/rt/trace.hpp"

namespace ergolift::rt {
namespace {

bool parse_udp(const std::string& option, const std::string& text, std::uint16_t& local, std::uint16_t& peer) {
  if (platform::parse_udp_ports(text, local, peer)) return true;
  std::cerr << "ergolift-rt run: " << option << ": '" << text << "' is not udp:LOCAL_PORT:PEER_PORT\n";
  return false;
}

std::vector<std::string> sensor_names() {
  control::ControllerInputs<S> in;
  return value_names([&](auto f) { visit_sensors<S>(in, f); });
}

bool write_record(const std::string& path, const platform::CandumpLog& log) {
  if (path.empty()) return true;
  std::string error;
  if (!platform::write_candump(path, log, error)) {
    std::cerr << "error: " << error << "\n";
    return false;
  }
  return true;
}

// The trace's channels by name onto the scenario's buses: a frame on "can1" is the bus the
// scenario calls can1, whatever order the trace met them in. A channel the scenario does not
// have, or a bus of the scenario the trace never mentions, is a trace of another robot.
bool assign_trace_buses(const std::string& path, const platform::DrivesConfig& drives,
                        platform::CandumpLog& log, std::string& error) {
  std::string names;
  for (const auto& b : drives.buses) names += (names.empty() ? "" : ", ") + b.interface;
  if (log.frames.empty()) {
    error = path + ": no frames";
    return false;
  }
  std::vector<std::uint8_t> to_bus(log.interfaces.size());
  std::vector<bool> seen(drives.buses.size(), false);
  for (std::size_t c = 0; c < log.interfaces.size(); ++c) {
    std::size_t b = 0;
    while (b < drives.buses.size() && drives.buses[b].interface != log.interfaces[c]) ++b;
    if (b == drives.buses.size()) {
      error = path + ": interface '" + log.interfaces[c] + "' is not a bus of the scenario (" + names + ")";
      return false;
    }
    to_bus[c] = static_cast<std::uint8_t>(b);
    seen[b] = true;
  }
  for (std::size_t b = 0; b < drives.buses.size(); ++b)
    if (!seen[b]) {
      error = path + ": the scenario's bus '" + drives.buses[b].interface + "' has no frames in the trace";
      return false;
    }
  for (auto& f : log.frames) f.bus = to_bus[f.bus];
  log.interfaces.clear();
  for (const auto& b : drives.buses) log.interfaces.push_back(b.interface);
  return true;
}

int run_replay(const Options& o, const std::string& dir) {
  platform::CandumpLog bus, feedback, expected;
  std::vector<CycleRow> rows;
  std::string error;
  if (!platform::read_candump(dir + "/can.log", bus, error) ||
      !read_cycles(dir + "/cycles.csv", sensor_names(), rows, error)) {
    std::cerr << "error: " << error << "\n";
    return 1;
  }
  auto computer = std::make_unique<Computer>();
  platform::DrivesConfig drives;
  if (!configure(o, dir + "/references.yaml", *computer, drives)) return 1;
  if (!assign_trace_buses(dir + "/can.log", drives, bus, error)) {
    std::cerr << "error: " << error << "\n";
    return 1;
  }
  split_trace(bus, feedback, expected);
  if (expected.frames.empty() || feedback.frames.empty()) {
    std::cerr << "error: " << dir << "/can.log: " << expected.frames.size() << " command and "
              << feedback.frames.size() << " feedback frames: nothing to replay against\n";
    return 1;
  }
  const std::int64_t t0 = feedback.frames.empty() ? 0 : feedback.frames.front().timestamp_ns;
  platform::ReplayTransport replay(std::move(feedback), expected.frames.size() + 1024);
  auto sensors = std::make_unique<control::ControllerInputs<S>>();
  int run_cycles = 0, failed_ticks = 0, fault_cycles = 0;
  EventLogger events(computer->drives());
  for (const CycleRow& row : rows) {
    unpack([&](auto f) { visit_sensors<S>(*sensors, f); }, row.values.data());
    replay.advance_to(row.now_ns - t0);
    const CycleResult r = computer->cycle(row.phase, row.now_ns, *sensors, replay);
    if (row.phase == Phase::run) {
      ++run_cycles;
      failed_ticks += r.tick != control::TickStatus::ok;
    }
    fault_cycles += r.drives_in_fault > 0;
    events.collect(computer->drives(), row.cycle);
  }
  events.finish();
  if (!write_record(o.record, replay.sent())) return 1;
  const CommandComparison c = compare_commands(expected, replay.sent(), o.torque_tolerance);
  std::cout << "ergolift-rt run: replayed " << dir << ": " << rows.size() << " cycles (" << run_cycles
            << " controller ticks, " << failed_ticks << " failed; " << fault_cycles
            << " with a drive in fault), " << c.compared << " of " << c.expected
            << " command frames match (largest target-torque difference " << c.torque_difference_max
            << " counts, tolerance " << o.torque_tolerance << ")\n";
  if (!c.match) {
    std::cerr << "error: " << dir << "/can.log: " << c.first_mismatch << "\n";
    return 1;
  }
  if (failed_ticks > 0) {
    std::cerr << "error: " << dir << "/cycles.csv: " << failed_ticks << " of " << run_cycles
              << " controller ticks failed\n";
    return 1;
  }
  return 0;
}

int run_udp(const Options& o) {
  std::uint16_t can_local = 0, can_peer = 0, sensors_local = 0, sensors_peer = 0;
  if (!parse_udp("--can", o.can, can_local, can_peer)) return 2;
  if (o.sensors.empty() || !parse_udp("--sensors", o.sensors, sensors_local, sensors_peer)) {
    if (o.sensors.empty()) std::cerr << "ergolift-rt run: --can udp needs --sensors udp:LOCAL:PEER\n";
    return 2;
  }
  if (o.references.empty()) {
    std::cerr << "ergolift-rt run: --can udp needs --references FILE\n";
    return 2;
  }
  auto computer = std::make_unique<Computer>();
  platform::DrivesConfig drives;
  if (!configure(o, o.references, *computer, drives)) return 1;
  platform::UdpTunnelSettings ts;
  ts.local_port = can_local;
  ts.peer_port = can_peer;
  ts.keep_sender_timestamps = true;  // lockstep: the simulator's clock
  std::vector<std::string> interfaces;
  for (const auto& b : drives.buses) {
    ts.channels.push_back(b.kind);
    interfaces.push_back(b.interface);
  }
  std::string error;
  auto tunnel = platform::UdpTunnel::open(ts, error);
  auto link = tunnel ? platform::UdpSocket::open("127.0.0.1", sensors_local, sensors_peer, error) : nullptr;
  if (!tunnel || !link) {
    std::cerr << "error: " << error << "\n";
    return 1;
  }
  std::unique_ptr<platform::RecordingTransport> recording;
  if (!o.record.empty()) recording = std::make_unique<platform::RecordingTransport>(*tunnel, interfaces);
  platform::Transport& t = recording ? static_cast<platform::Transport&>(*recording) : *tunnel;

  constexpr int kSensors = kSensorValues<S>, kReport = kReportValues<S>;
  std::vector<std::uint8_t> datagram(kMaxMessageBytes<S> + 1);
  std::vector<double> values(static_cast<std::size_t>(std::max(kSensors, kReport)));
  auto sensors = std::make_unique<control::ControllerInputs<S>>();
  auto report = std::make_unique<Report<S>>();
  long cycles = 0, run_cycles = 0, failed_ticks = 0, fault_cycles = 0;
  std::uint64_t malformed = 0, wrong_layout = 0;
  EventLogger events(computer->drives());
  for (;;) {
    if (!link->wait_readable(o.timeout_ms)) {
      std::cerr << "error: --sensors " << o.sensors << ": no message from the simulator in " << o.timeout_ms << " ms\n";
      return 1;
    }
    std::size_t size = 0;
    MessageHeader h;
    if (link->receive(datagram.data(), datagram.size(), size) != platform::UdpSocket::Result::ok) continue;
    // Only the simulator's socket reaches here (UdpSocket drops other senders); what is not
    // a sensor message of this scenario's layout is dropped and counted, never fatal.
    if (size > datagram.size() || !decode_message(datagram.data(), size, h, values.data(), kSensors) ||
        h.kind != MessageKind::sensors) {
      ++malformed;
      continue;
    }
    if (h.phase == Phase::stop) break;
    if (h.n_values == 0 && h.phase == Phase::hold) {  // the simulator's hello: answer, run nothing
      MessageHeader out = h;
      out.kind = MessageKind::report;
      out.flags = 0;
      out.can_frames = 0;
      const std::size_t n = encode_message(out, values.data(), datagram.data());
      link->send(datagram.data(), n);
      continue;
    }
    if (h.n_values != static_cast<std::uint32_t>(kSensors)) {
      if (wrong_layout++ == 0)
        std::cerr << "warning: --sensors: a sensor message with " << h.n_values << " values, this loop (scenario "
                  << S::name << ") expects " << kSensors << "; dropped (each such message is counted)\n";
      continue;
    }
    unpack([&](auto f) { visit_sensors<S>(*sensors, f); }, values.data());
    // The drives' answers to the last SYNC, which the simulator sent before this message.
    std::uint32_t taken = static_cast<std::uint32_t>(computer->drives().take(t));
    while (taken < h.can_frames) {
      if (!tunnel->wait_readable(o.timeout_ms)) {
        std::cerr << "error: --can " << o.can << ": " << h.can_frames - taken << " of the simulator's "
                  << h.can_frames << " frames of cycle " << h.cycle << " did not arrive in " << o.timeout_ms << " ms\n";
        return 1;
      }
      taken += static_cast<std::uint32_t>(computer->drives().take(t));
    }
    const CycleResult r = computer->step(h.phase, h.now_ns, *sensors, t);
    events.collect(computer->drives(), h.cycle);
    fault_cycles += r.drives_in_fault > 0;
    ++cycles;
    if (h.phase == Phase::run) {
      ++run_cycles;
      failed_ticks += r.tick != control::TickStatus::ok;
    }
    report->from_outputs(computer->outputs());
    if (h.phase == Phase::run) report->tick_status = static_cast<double>(r.tick);
    report->drive_conditions = r.drive_conditions;
    report->drives_in_fault = r.drives_in_fault;
    report->torques_clamped = r.torques_clamped;
    pack([&](auto f) { visit_report<S>(static_cast<const Report<S>&>(*report), f); }, values.data());
    MessageHeader out = h;
    out.kind = MessageKind::report;
    out.flags = r.ready ? kReady : 0;
    out.can_frames = static_cast<std::uint32_t>(r.frames_sent);
    out.n_values = kReport;
    const std::size_t n = encode_message(out, values.data(), datagram.data());
    if (link->send(datagram.data(), n) != platform::UdpSocket::Result::ok) {
      std::cerr << "error: --sensors " << o.sensors << ": cannot send the report: errno " << link->last_errno() << "\n";
      return 1;
    }
  }
  events.finish();
  if (recording) {
    // The lockstep clock is the simulator's, from 0: the record is moved to the epoch.
    platform::CandumpLog log = recording->log();
    if (platform::on_own_clock(log)) platform::shift_timestamps(log, platform::epoch_now_ns());
    if (!write_record(o.record, log)) return 1;
  }
  std::cout << "ergolift-rt run: " << cycles << " cycles over " << o.can << " (" << run_cycles
            << " controller ticks, " << failed_ticks << " failed; " << fault_cycles
            << " with a drive in fault), " << tunnel->malformed()
            << " malformed datagrams, " << computer->drives().master().bus(0).unknown_ids
            << " unknown identifiers on bus 0; sensors: " << malformed << " malformed and " << wrong_layout
            << " of another layout dropped; " << link->foreign() + tunnel->foreign()
            << " datagrams from other senders dropped\n";
  return 0;
}

}  // namespace

int run_loop(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << kRunUsage;
      return 0;
    }
  Options o;
  if (!parse_run_options(argc, argv, o)) return 2;
  if (o.clock == "realtime") {
    if (o.can.rfind("replay:", 0) == 0) {
      std::cerr << "ergolift-rt run: --can " << o.can << ": a trace is replayed on its own clock (--clock lockstep)\n";
      return 2;
    }
    return run_realtime(o);
  }
  if (o.can.rfind("replay:", 0) == 0) return run_replay(o, o.can.substr(7));
  if (o.can.rfind("udp:", 0) == 0) return run_udp(o);
  if (o.can.rfind("socketcan", 0) == 0) {
    std::cerr << "ergolift-rt run: --can " << o.can << ": real drives run on the own clock (--clock realtime)\n";
    return 2;
  }
  std::cerr << "ergolift-rt run: --can: '" << o.can << "' is none of udp:LOCAL:PEER, replay:DIR, socketcan[:LIST]\n";
  return 2;
}

}  // namespace ergolift::rt
