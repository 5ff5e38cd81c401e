#pragma once
// The simulated robot's joints through the robot computer's real CAN stack, for a generated
// scenario S (include S's generated controller header before this one):
//
//   memory        the robot computer (firmware/rt RobotComputer: the drives' master and the
//                 controller) in this process, on one end of an in-memory bus; the
//                 simulated drives on the other. Optionally records a hardware-in-loop
//                 trace (firmware/rt trace.hpp) of what the robot computer saw and did.
//   udp           `ergolift-rt run --can udp:… --sensors udp:…` in another process: the
//                 drives' frames over the UDP tunnel, and once per cycle the sensors out and
//                 the robot computer's report back (cycle_messages.hpp), in lockstep with
//                 the simulated clock.
//
// Both run the same code on the robot computer's side, so their measures agree.
#include <chrono>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ergolift/scenario/atomic_file.hpp"
#include "ergolift/scenario/references.hpp"
#include "ergolift/platform/candump_log.hpp"
#include "ergolift/platform/memory_bus.hpp"
#include "ergolift/platform/udp_socket.hpp"
#include "ergolift/platform/udp_tunnel.hpp"
#include "ergolift/rt/robot_computer.hpp"
#include "ergolift/rt/trace.hpp"
#include "ergolift/sim/lossy_transport.hpp"
#include "ergolift/sim/simulated_drives.hpp"

namespace ergolift::sim {

struct RobotComputerLinkOptions {
  std::string drives = "memory";  // memory | udp:LOCAL:PEER (the CAN tunnel)
  std::string sensors;            // udp:LOCAL:PEER (with --drives udp)
  std::string trace_dir;          // memory: record a trace into this folder
  std::int64_t trace_epoch_s = 0; // the trace's start on the epoch clock (s); 0: when written
  std::vector<std::string> references_joints;  // for the trace's references.yaml
  std::vector<Eigen::VectorXd> references;
  safety::SafetyParameters safety;  // memory: the scenario's (config::safety_parameters)
  int timeout_ms = 10000;         // udp: longest wait for the robot computer
  int startup_timeout_ms = 60000; // udp: longest wait for it to start answering
};

template <class S>
class RobotComputerLink {
 public:
  using Inputs = control::ControllerInputs<S>;
  using Outputs = control::ControllerOutputs<S>;

  // Throws ergolift::InputError-like std::invalid_argument (bad options) or
  // std::runtime_error (the sockets, the drives).
  RobotComputerLink(const RobotComputerLinkOptions& o, const platform::DrivesConfig& drives,
                    const control::ControllerParameters<S>& params)
      : o_(o), drives_(drives, joint_names()) {
    std::vector<can::pdo::BusKind> kinds;
    for (const auto& b : drives.buses) {
      kinds.push_back(b.kind);
      interfaces_.push_back(b.interface);
      bus_names_.push_back(b.name);
    }
    std::string error;
    if (o.drives == "memory") {
      bus_ = std::make_unique<platform::MemoryBus>(kinds);
      master_end_ = &bus_->attach(4096);
      drives_end_ = &bus_->attach(4096);
      computer_ = std::make_unique<rt::RobotComputer<S>>();
      if (!computer_->configure(drives, params, error, nullptr, o.safety)) throw std::invalid_argument(error);
      lossy_ = std::make_unique<LossyTransport>(*master_end_);
      if (!o.trace_dir.empty())
        recording_ = std::make_unique<platform::RecordingTransport>(*lossy_, interfaces_);
      drive_side_ = drives_end_;
    } else {
      std::uint16_t local = 0, peer = 0, s_local = 0, s_peer = 0;
      parse_udp("--drives", o.drives, local, peer);
      parse_udp("--sensors", o.sensors, s_local, s_peer);
      if (!o.trace_dir.empty())
        throw std::invalid_argument("--record-trace: traces are recorded with --drives memory "
                                    "(ergolift-rt run --record records the udp run's frames)");
      platform::UdpTunnelSettings ts;
      ts.local_port = local;
      ts.peer_port = peer;
      ts.channels = kinds;
      ts.keep_sender_timestamps = true;
      tunnel_ = platform::UdpTunnel::open(ts, error);
      if (tunnel_) link_ = platform::UdpSocket::open("127.0.0.1", s_local, s_peer, error);
      if (!tunnel_ || !link_) throw std::runtime_error(error);
      drive_side_ = tunnel_.get();
    }
    datagram_.resize(rt::kMaxMessageBytes<S> + 1);
    values_.resize(static_cast<std::size_t>(std::max(rt::kSensorValues<S>, rt::kReportValues<S>)));
    report_ = std::make_unique<rt::Report<S>>();
  }

  // Powers the drives and holds the world at `in` (joints at rest at in.q_robot.s) while the
  // robot computer enables them, one cycle per `period_ns` from `now_ns`, which it advances.
  void enable(const Inputs& in, std::int64_t& now_ns, std::int64_t period_ns, int max_cycles = 1000) {
    const auto nj = static_cast<Eigen::Index>(S::Robot::n_joints);
    const Eigen::VectorXd s0 = in.q_robot.s, zero = Eigen::VectorXd::Zero(nj);
    if (link_) handshake(now_ns);
    set_time(now_ns);
    frames_to_computer_ = static_cast<std::uint32_t>(drives_.power_on(*drive_side_, now_ns));
    for (int c = 0; c < max_cycles; ++c) {
      now_ns += period_ns;
      drives_.set_joints(s0, zero);
      if (computer_cycle(rt::Phase::hold, now_ns, in)) return;
      set_time(now_ns + period_ns / 10);
      frames_to_computer_ = static_cast<std::uint32_t>(drives_.answer(*drive_side_, now_ns + period_ns / 10));
    }
    throw std::runtime_error("drives: not all drives reached operation enabled in " +
                             std::to_string(max_cycles) + " cycles");
  }

  // One control cycle: the robot computer ticks on `in` (its joints from the drives), and
  // the drives, seeing the joints at `in`'s state, latch its torques and answer.
  control::TickStatus cycle(std::int64_t now_ns, std::int64_t period_ns, const Inputs& in, Outputs& out) {
    drives_.set_joints(in.q_robot.s, in.nu_robot.template tail<S::Robot::n_joints>());
    if (spike_joint_ >= 0) {
      drives_.offset_position(static_cast<std::size_t>(spike_joint_), spike_rad_);
      spike_joint_ = -1;
    }
    if (skip_cycles_ > 0) {
      // The robot computer is late: no SYNC, no commands; the drives keep their torques.
      --skip_cycles_;
      if (skip_cycles_ == 0) context_.overrun = true;
      out = report_->out;
      set_time(now_ns + period_ns / 10);
      frames_to_computer_ += static_cast<std::uint32_t>(drives_.answer(*drive_side_, now_ns + period_ns / 10));
      if (lossy_) lossy_->end_cycle();
      return out.status;
    }
    computer_cycle(rt::Phase::run, now_ns, in);
    context_.overrun = false;
    if (lossy_) lossy_->end_cycle();
    clamped_ticks_ += report_->torques_clamped > 0.0;
    out = report_->out;
    set_time(now_ns + period_ns / 10);
    frames_to_computer_ = static_cast<std::uint32_t>(drives_.answer(*drive_side_, now_ns + period_ns / 10));
    return out.status;
  }

  // A run that ends early (an exception) still tells the robot computer to stop.
  ~RobotComputerLink() {
    if (link_ && !finished_) {
      try {
        send_message(rt::Phase::stop, 0, nullptr);
      } catch (const std::exception&) {
      }
    }
  }
  RobotComputerLink(const RobotComputerLink&) = delete;
  RobotComputerLink& operator=(const RobotComputerLink&) = delete;

  [[nodiscard]] double applied_torque(std::size_t j) const { return drives_.applied_torque(j); }
  // Run cycles in which the robot computer clamped a torque to its effort limit.
  [[nodiscard]] std::uint64_t clamped_ticks() const noexcept { return clamped_ticks_; }

  // Fault injection (--drives memory; fault_injection.hpp): the robot computer, its end of
  // the bus, the simulated drives, what its loop knows of a cycle, a stall of its cycles,
  // an encoder spike on the next SYNC.
  [[nodiscard]] rt::RobotComputer<S>* computer() noexcept { return computer_.get(); }
  [[nodiscard]] LossyTransport* lossy() noexcept { return lossy_.get(); }
  [[nodiscard]] SimulatedDrives& simulated_drives() noexcept { return drives_; }
  // Fault injection over udp: before each cycle's message, `per_cycle` malformed datagrams
  // from the simulator's own socket (the robot computer's configured peer) to its sensors
  // port, in turn random bytes, a truncated sensor message, a report where a sensor message
  // belongs and a sensor message of another layout. The robot computer must drop and count
  // every one, and run as if they had not been sent.
  void send_malformed(int per_cycle) noexcept { malformed_per_cycle_ = per_cycle; }
  [[nodiscard]] std::uint64_t malformed_sent() const noexcept { return malformed_sent_; }
  [[nodiscard]] bool over_udp() const noexcept { return link_ != nullptr; }
  void set_person_fresh(bool fresh) noexcept { context_.person_fresh = fresh; }
  void skip_cycles(int n) noexcept { skip_cycles_ = n; }
  void spike_encoder(int joint, double rad) noexcept {
    spike_joint_ = joint;
    spike_rad_ = rad;
  }
  // The index of the bus named `name`; -1 if there is none.
  [[nodiscard]] int bus_index(const std::string& name) const {
    for (std::size_t i = 0; i < bus_names_.size(); ++i)
      if (bus_names_[i] == name) return static_cast<int>(i);
    return -1;
  }
  [[nodiscard]] const std::vector<std::string>& bus_names() const noexcept { return bus_names_; }

  // The end of the run: the trace's files, or the stop message to the robot computer.
  void finish(std::int64_t now_ns) {
    finished_ = true;
    if (link_) {
      send_message(rt::Phase::stop, now_ns, nullptr);
      return;
    }
    if (!recording_) return;
    std::filesystem::create_directories(o_.trace_dir);
    control::ControllerInputs<S> in;
    const auto names = rt::value_names([&](auto f) { rt::visit_sensors<S>(in, f); });
    // On the epoch clock (platform::on_own_clock), can.log and cycles.csv by the same offset:
    // the replay's clock is the rows' time since the first feedback frame.
    platform::CandumpLog log = recording_->log();
    std::vector<rt::CycleRow> rows = rows_;
    if (platform::on_own_clock(log)) {
      const std::int64_t epoch = o_.trace_epoch_s > 0 ? o_.trace_epoch_s * 1'000'000'000 : platform::epoch_now_ns();
      platform::shift_timestamps(log, epoch);
      for (auto& r : rows) r.now_ns += epoch;
    }
    std::string error;
    if (!platform::write_candump(o_.trace_dir + "/can.log", log, error) ||
        !ergolift::write_file_atomically(o_.trace_dir + "/cycles.csv", rt::format_cycles(names, rows), error) ||
        !ergolift::write_file_atomically(o_.trace_dir + "/references.yaml",
                                         scenario::format_references(scenario::robot_references(o_.references_joints, o_.references)), error))
      throw std::runtime_error(error);
  }

 private:
  static std::vector<std::string> joint_names() {
    return {S::Robot::joint_names.begin(), S::Robot::joint_names.end()};
  }

  static void parse_udp(const std::string& option, const std::string& text, std::uint16_t& local,
                        std::uint16_t& peer) {
    if (!platform::parse_udp_ports(text, local, peer))
      throw std::invalid_argument(option + ": '" + text + "' is not udp:LOCAL_PORT:PEER_PORT");
  }

  void set_time(std::int64_t now_ns) {
    if (bus_) bus_->set_time(now_ns);
  }

  platform::Transport& master_transport() {
    if (recording_) return *recording_;
    return *lossy_;
  }

  // The robot computer's part of a cycle; true when it reports ready (hold) or ran (run).
  // Afterwards the drives have taken every frame it sent (and answered SYNC with the joint
  // state set before).
  bool computer_cycle(rt::Phase phase, std::int64_t now_ns, const Inputs& in) {
    if (computer_) {
      set_time(now_ns);
      if (recording_) {
        rt::CycleRow row{phase, cycle_, now_ns, std::vector<double>(static_cast<std::size_t>(rt::kSensorValues<S>))};
        rt::pack([&](auto f) { rt::visit_sensors<S>(in, f); }, row.values.data());
        rows_.push_back(std::move(row));
      }
      ++cycle_;
      const rt::CycleResult r = computer_->cycle(phase, now_ns, in, master_transport(), context_);
      report_->from_outputs(computer_->outputs());
      if (phase == rt::Phase::run) report_->out.status = r.tick;
      report_->drive_conditions = r.drive_conditions;
      report_->drives_in_fault = r.drives_in_fault;
      report_->torques_clamped = r.torques_clamped;
      drives_.take(*drive_side_, now_ns);
      return r.ready;
    }
    rt::pack([&](auto f) { rt::visit_sensors<S>(in, f); }, values_.data());
    if (phase == rt::Phase::run) send_malformed_datagrams(now_ns);
    send_message(phase, now_ns, values_.data());
    const rt::MessageHeader h = await_report(o_.timeout_ms, false);
    report_->to_outputs();
    std::uint32_t taken = static_cast<std::uint32_t>(drives_.take(*drive_side_, now_ns));
    while (taken < h.can_frames) {
      if (!tunnel_->wait_readable(o_.timeout_ms))
        throw std::runtime_error("--drives " + o_.drives + ": " + std::to_string(h.can_frames - taken) +
                                 " of the robot computer's frames of cycle " + std::to_string(h.cycle) +
                                 " did not arrive");
      taken += static_cast<std::uint32_t>(drives_.take(*drive_side_, now_ns));
    }
    return (h.flags & rt::kReady) != 0;
  }

  void send_message(rt::Phase phase, std::int64_t now_ns, const double* values) {
    rt::MessageHeader h;
    h.kind = rt::MessageKind::sensors;
    h.phase = phase;
    h.cycle = cycle_;
    h.now_ns = now_ns;
    h.can_frames = values != nullptr ? frames_to_computer_ : 0;
    h.n_values = values != nullptr ? rt::kSensorValues<S> : 0;
    const std::size_t n = rt::encode_message(h, values, datagram_.data());
    if (link_->send(datagram_.data(), n) == platform::UdpSocket::Result::io_error)
      throw std::runtime_error("--sensors " + o_.sensors + ": send failed, errno " + std::to_string(link_->last_errno()));
    frames_to_computer_ = 0;  // the message accounts for them
  }

  void send_malformed_datagrams(std::int64_t now_ns) {
    for (int i = 0; i < malformed_per_cycle_; ++i) {
      rt::MessageHeader h;
      h.cycle = cycle_;
      h.now_ns = now_ns;
      h.phase = rt::Phase::run;
      std::size_t n = 0;
      switch (malformed_sent_ % 4) {
        case 0:  // random bytes
          n = 1 + garbage_rng_() % 255;
          for (std::size_t b = 0; b < n; ++b) garbage_[b] = static_cast<std::uint8_t>(garbage_rng_());
          break;
        case 1:  // a sensor message cut short
          h.kind = rt::MessageKind::sensors;
          h.n_values = static_cast<std::uint32_t>(rt::kSensorValues<S>);
          n = rt::encode_message(h, values_.data(), garbage_.data()) / 2;
          break;
        case 2:  // a report, which only the robot computer sends
          h.kind = rt::MessageKind::report;
          h.n_values = 3;
          n = rt::encode_message(h, values_.data(), garbage_.data());
          break;
        default:  // a sensor message of another layout
          h.kind = rt::MessageKind::sensors;
          h.n_values = 3;
          n = rt::encode_message(h, values_.data(), garbage_.data());
          break;
      }
      if (link_->send(garbage_.data(), n) == platform::UdpSocket::Result::io_error)
        throw std::runtime_error("--sensors " + o_.sensors + ": send failed, errno " + std::to_string(link_->last_errno()));
      ++malformed_sent_;
    }
  }

  // The report of the current cycle (older ones, answers to repeated messages, are skipped);
  // `hello`: the empty answer to the handshake.
  rt::MessageHeader await_report(int timeout_ms, bool hello) {
    rt::MessageHeader h;
    for (;;) {
      if (!link_->wait_readable(timeout_ms))
        throw std::runtime_error("--sensors " + o_.sensors + ": the robot computer (ergolift-rt run) did not answer cycle " +
                                 std::to_string(cycle_) + " in " + std::to_string(timeout_ms) + " ms");
      std::size_t size = 0;
      if (link_->receive(datagram_.data(), datagram_.size(), size) != platform::UdpSocket::Result::ok) continue;
      if (size > datagram_.size() ||
          !rt::decode_message(datagram_.data(), size, h, values_.data(), rt::kReportValues<S>) ||
          h.kind != rt::MessageKind::report || h.cycle != cycle_)
        continue;
      if (hello && h.n_values == 0) {
        ++cycle_;
        return h;
      }
      if (h.n_values != static_cast<std::uint32_t>(rt::kReportValues<S>))
        throw std::runtime_error("--sensors: a report with " + std::to_string(h.n_values) + " values, expected " +
                                 std::to_string(rt::kReportValues<S>) + " (ergolift-rt built for another scenario?)");
      rt::unpack([&](auto f) { rt::visit_report<S>(*report_, f); }, values_.data());
      ++cycle_;
      return h;
    }
  }

  // Until the robot computer answers: a hold message without values (a hello, which it
  // answers without running a cycle), every 100 ms.
  void handshake(std::int64_t now_ns) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(o_.startup_timeout_ms);
    for (;;) {
      send_message(rt::Phase::hold, now_ns, nullptr);
      try {
        await_report(100, true);
        return;
      } catch (const std::runtime_error&) {
        if (std::chrono::steady_clock::now() > deadline)
          throw std::runtime_error("--sensors " + o_.sensors + ": no robot computer (ergolift-rt run) answered in " +
                                   std::to_string(o_.startup_timeout_ms) + " ms");
      }
    }
  }

  RobotComputerLinkOptions o_;
  SimulatedDrives drives_;
  std::vector<std::string> interfaces_;
  // memory
  std::unique_ptr<platform::MemoryBus> bus_;
  platform::MemoryBus::Endpoint* master_end_ = nullptr;
  platform::MemoryBus::Endpoint* drives_end_ = nullptr;
  std::unique_ptr<rt::RobotComputer<S>> computer_;
  std::unique_ptr<LossyTransport> lossy_;
  std::unique_ptr<platform::RecordingTransport> recording_;
  std::vector<std::string> bus_names_;
  rt::CycleContext context_;
  int skip_cycles_ = 0, spike_joint_ = -1;
  double spike_rad_ = 0.0;
  std::vector<rt::CycleRow> rows_;
  // udp
  std::unique_ptr<platform::UdpTunnel> tunnel_;
  std::unique_ptr<platform::UdpSocket> link_;
  int malformed_per_cycle_ = 0;
  std::uint64_t malformed_sent_ = 0;
  std::vector<std::uint8_t> garbage_ = std::vector<std::uint8_t>(rt::kMaxMessageBytes<S> + 256);
  std::mt19937 garbage_rng_{7};
  platform::Transport* drive_side_ = nullptr;
  std::uint32_t frames_to_computer_ = 0;
  std::uint64_t cycle_ = 0;
  std::vector<std::uint8_t> datagram_;
  std::vector<double> values_;
  std::unique_ptr<rt::Report<S>> report_;
  bool finished_ = false;
  std::uint64_t clamped_ticks_ = 0;
};

}  // namespace ergolift::sim
