#pragma once
// `ergolift sim --realtime --drives udp:… --sensors udp:…`: the simulated robot as a robot
// computer sees a real one, for `ergolift-rt run --clock realtime` in another process, for
// a generated scenario S (include S's generated controller header before this one).
//
// The world is paced at wall-clock time, one control period per deadline
// (platform::PeriodicClock), and nothing waits for the robot computer: each period its
// simulated CiA 402 drives take whatever frames arrived on the UDP tunnel (torques, SYNC),
// answer each SYNC with the joints' state, and apply their latched torques through the
// step; the robot's other sensors — the base IMU (the world's orientation and angular
// velocity) and the feet's measured normal forces — go out on the sensors socket
// (cycle_messages.hpp, MessageKind imu), with the start's localization (MessageKind start)
// until the robot computer reports its first tick. Its reports come back on the same
// socket, the newest kept, for the simulator's measures. The person reaches the robot
// computer over DDS, not here.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ergolift/platform/periodic_clock.hpp"
#include "ergolift/platform/realtime_setup.hpp"
#include "ergolift/platform/udp_socket.hpp"
#include "ergolift/platform/udp_tunnel.hpp"
#include "ergolift/rt/cycle_messages.hpp"
#include "ergolift/sim/foot_normal_forces.hpp"
#include "ergolift/sim/simulated_drives.hpp"
#include "ergolift/sim/world.hpp"

namespace ergolift::sim {

struct RealtimeLinkStatistics {
  std::uint64_t periods = 0;
  std::uint64_t periods_without_report = 0;  // run periods in which no new report arrived
  std::uint64_t reports = 0, rejected = 0;
  std::uint64_t clamped_reports = 0;  // reports of a tick whose torques were clamped
};

template <class S>
class RealtimeRobotLink {
 public:
  using Outputs = control::ControllerOutputs<S>;

  // Throws std::invalid_argument (bad specs) or std::runtime_error (the sockets).
  RealtimeRobotLink(const std::string& drives_spec, const std::string& sensors_spec,
                    const platform::DrivesConfig& drives, std::int64_t period_ns)
      // No SYNC watchdog in the drives: on a machine that is not real-time the robot
      // computer's process can be descheduled for longer than a drive waits; the lockstep
      // simulation (robot_computer_link.hpp) runs the watchdog on simulated time.
      : drives_(drives, {S::Robot::joint_names.begin(), S::Robot::joint_names.end()}, 0), clock_(period_ns),
        sensors_spec_(sensors_spec) {
    std::uint16_t local = 0, peer = 0, s_local = 0, s_peer = 0;
    if (!platform::parse_udp_ports(drives_spec, local, peer))
      throw std::invalid_argument("--drives: '" + drives_spec + "' is not udp:LOCAL_PORT:PEER_PORT");
    if (!platform::parse_udp_ports(sensors_spec, s_local, s_peer))
      throw std::invalid_argument("--sensors: '" + sensors_spec + "' is not udp:LOCAL_PORT:PEER_PORT");
    platform::UdpTunnelSettings ts;
    ts.local_port = local;
    ts.peer_port = peer;
    for (const auto& b : drives.buses) ts.channels.push_back(b.kind);
    ts.keep_sender_timestamps = false;  // the drives' own clock
    std::string error;
    tunnel_ = platform::UdpTunnel::open(ts, error);
    if (tunnel_) socket_ = platform::UdpSocket::open("127.0.0.1", s_local, s_peer, error);
    if (!tunnel_ || !socket_) throw std::runtime_error(error);
    // The world's thread answers within the period like a drive: SCHED_FIFO below the robot
    // computer's loop where the machine permits it (refused: one warning, the run goes on).
    platform::RealtimeRequest request;
    request.fifo_priority = 70;
    request.lock_memory = false;
    for (const auto& line : platform::acquire_realtime(request).refused)
      std::fprintf(stderr, "ergolift sim --realtime: warning: %s\n", line.c_str());
    datagram_.resize(rt::kMaxMessageBytes<S> + 1);
    values_.resize(static_cast<std::size_t>(std::max(rt::kSensorValues<S>, rt::kReportValues<S>)));
    report_ = std::make_unique<rt::Report<S>>();
  }

  // A run that ends early (an exception) still tells the robot computer to stop.
  ~RealtimeRobotLink() {
    if (finished_) return;
    try {
      stop();
    } catch (const std::exception&) {
    }
  }
  RealtimeRobotLink(const RealtimeRobotLink&) = delete;
  RealtimeRobotLink& operator=(const RealtimeRobotLink&) = delete;

  // Powers the drives and holds the world (joints at rest at `s0`) until the robot
  // computer's controller reports its first tick; `held` runs once per held period (the
  // suit keeps publishing the person standing). Throws after `timeout_s`.
  void enable(const World& world, const Eigen::VectorXd& s0, const rt::StartPoses& start,
              const std::function<void()>& held, double timeout_s) {
    start_ = start;
    clock_.start();
    drives_.power_on(*tunnel_, platform::PeriodicClock::now_ns());
    const auto limit = static_cast<std::uint64_t>(timeout_s * 1e9 / static_cast<double>(clock_.period_ns()));
    for (std::uint64_t k = 0; k < limit; ++k) {
      exchange(world, s0, Eigen::VectorXd::Zero(s0.size()), true);
      if (held) held();
      if (stats_.reports > 0) return;
    }
    throw std::runtime_error("--sensors " + sensors_spec_ + ": the robot computer (ergolift-rt run --clock realtime) " +
                             "did not start its controller in " + std::to_string(timeout_s) + " s");
  }

  // One period of the run: the newest report's outputs in `out` (the previous ones when no
  // new report came), its tick status returned.
  control::TickStatus cycle(const World& world, const Eigen::VectorXd& s, const Eigen::VectorXd& s_dot, Outputs& out) {
    const std::uint64_t before = stats_.reports;
    exchange(world, s, s_dot, false);
    stats_.periods_without_report += stats_.reports == before;
    out = report_->out;
    return out.status;
  }

  [[nodiscard]] double applied_torque(std::size_t j) const { return drives_.applied_torque(j); }
  [[nodiscard]] const RealtimeLinkStatistics& statistics() const noexcept { return stats_; }
  [[nodiscard]] const platform::ClockStatistics& clock_statistics() const noexcept { return clock_.statistics(); }

  // The end of the run: a stop message, which ends the robot computer's loop.
  void stop() {
    finished_ = true;
    send(rt::MessageKind::imu, rt::Phase::stop, 0);
  }

 private:
  // One period: wait for the deadline, the drives' frames in and their answers out, the
  // robot's sensors out, the reports in.
  void exchange(const World& world, const Eigen::VectorXd& s, const Eigen::VectorXd& s_dot, bool with_start) {
    const std::int64_t now = clock_.wait();
    ++stats_.periods;
    drives_.take(*tunnel_, now);
    drives_.set_joints(s, s_dot);
    drives_.answer(*tunnel_, now);
    measure(world);
    rt::pack([&](auto f) { rt::visit_imu(imu_, f); }, values_.data());
    send(rt::MessageKind::imu, rt::Phase::run, rt::kImuValues);
    if (with_start) {
      rt::pack([&](auto f) { rt::visit_start(start_, f); }, values_.data());
      send(rt::MessageKind::start, rt::Phase::hold, rt::kStartValues);
    }
    receive_reports();
  }

  // The base IMU (ideal: the world's orientation and angular velocity in the base frame)
  // and the feet's normal forces.
  void measure(const World& world) {
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
    Eigen::VectorXd s, nu;
    world.robot_state(p, R, s, nu);
    imu_.R_IB = R;
    imu_.omega_B = R.transpose() * nu.segment<3>(3);
    const std::array<double, 2> fz = robot_foot_normal_forces<S>(world);
    imu_.foot_normal_force = Eigen::Vector2d(fz[0], fz[1]);
  }

  void send(rt::MessageKind kind, rt::Phase phase, int n_values) {
    rt::MessageHeader h;
    h.kind = kind;
    h.phase = phase;
    h.cycle = stats_.periods;
    h.now_ns = platform::PeriodicClock::now_ns();
    h.n_values = static_cast<std::uint32_t>(n_values);
    const std::size_t n = rt::encode_message(h, values_.data(), datagram_.data());
    if (socket_->send(datagram_.data(), n) == platform::UdpSocket::Result::io_error)
      throw std::runtime_error("--sensors " + sensors_spec_ + ": send failed, errno " + std::to_string(socket_->last_errno()));
  }

  void receive_reports() {
    for (;;) {
      std::size_t size = 0;
      if (socket_->receive(datagram_.data(), datagram_.size(), size) != platform::UdpSocket::Result::ok) return;
      rt::MessageHeader h;
      if (size > datagram_.size() ||
          !rt::decode_message(datagram_.data(), size, h, values_.data(), rt::kReportValues<S>) ||
          h.kind != rt::MessageKind::report || h.n_values != static_cast<std::uint32_t>(rt::kReportValues<S>)) {
        ++stats_.rejected;
        continue;
      }
      rt::unpack([&](auto f) { rt::visit_report<S>(*report_, f); }, values_.data());
      report_->to_outputs();
      ++stats_.reports;
      stats_.clamped_reports += report_->torques_clamped > 0.0;
    }
  }

  SimulatedDrives drives_;
  platform::PeriodicClock clock_;
  std::string sensors_spec_;
  std::unique_ptr<platform::UdpTunnel> tunnel_;
  std::unique_ptr<platform::UdpSocket> socket_;
  std::vector<std::uint8_t> datagram_;
  std::vector<double> values_;
  std::unique_ptr<rt::Report<S>> report_;
  rt::RobotSensors imu_;
  rt::StartPoses start_;
  RealtimeLinkStatistics stats_;
  bool finished_ = false;
};

}  // namespace ergolift::sim
