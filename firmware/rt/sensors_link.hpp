#pragma once
// ergolift-rt run --clock realtime --sensors udp:LOCAL:PEER: the robot's own sensors that
// are not on the drives' buses (the base IMU, the feet's force sensors) and the start's
// localization, from `ergolift sim --realtime` (cycle_messages.hpp: MessageKind imu and
// start), and the cycle's report back to it for its measures. Not in lockstep: each cycle
// takes every waiting datagram and keeps the newest of each kind. A datagram from another
// sender, of another layout or of another kind is counted and dropped, never fatal.
// After open(), nothing allocates; the socket is non-blocking.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "ergolift/platform/udp_socket.hpp"
#include "run_setup.hpp"
#include "ergolift/rt/cycle_messages.hpp"

namespace ergolift::rt {

class SensorsLink {
 public:
  // nullptr and `error` for a malformed spec or a socket that cannot be opened.
  static std::unique_ptr<SensorsLink> open(const std::string& spec, std::string& error) {
    std::uint16_t local = 0, peer = 0;
    if (!platform::parse_udp_ports(spec, local, peer)) {
      error = "--sensors: '" + spec + "' is not udp:LOCAL_PORT:PEER_PORT";
      return nullptr;
    }
    auto socket = platform::UdpSocket::open("127.0.0.1", local, peer, error);
    if (!socket) return nullptr;
    return std::unique_ptr<SensorsLink>(new SensorsLink(std::move(socket)));
  }

  // Every waiting datagram in.
  void poll() noexcept {
    for (;;) {
      std::size_t size = 0;
      if (socket_->receive(datagram_.data(), datagram_.size(), size) != platform::UdpSocket::Result::ok) return;
      MessageHeader h;
      if (size > datagram_.size() || !decode_message(datagram_.data(), size, h, values_.data(), kMaxValues)) {
        ++rejected_;
        continue;
      }
      if (h.phase == Phase::stop) stop_ = true;
      if (h.kind == MessageKind::imu && h.n_values == kImuValues) {
        unpack([&](auto f) { visit_imu(imu_, f); }, values_.data());
        ++imu_samples_;
      } else if (h.kind == MessageKind::start && h.n_values == kStartValues) {
        unpack([&](auto f) { visit_start(start_, f); }, values_.data());
        has_start_ = true;
      } else if (h.phase != Phase::stop) {
        ++rejected_;
      }
    }
  }

  // The cycle's report (best effort: a full socket buffer drops it, counted).
  void send_report(Report<S>& report, std::uint64_t cycle, std::int64_t now_ns) noexcept {
    pack([&](auto f) { visit_report<S>(report, f); }, values_.data());
    MessageHeader h;
    h.kind = MessageKind::report;
    h.phase = Phase::run;
    h.flags = kReady;
    h.cycle = cycle;
    h.now_ns = now_ns;
    h.n_values = kReportValues<S>;
    const std::size_t n = encode_message(h, values_.data(), datagram_.data());
    if (socket_->send(datagram_.data(), n) != platform::UdpSocket::Result::ok) ++reports_dropped_;
  }

  [[nodiscard]] bool has_imu() const noexcept { return imu_samples_ > 0; }
  [[nodiscard]] bool has_start() const noexcept { return has_start_; }
  [[nodiscard]] bool stop_requested() const noexcept { return stop_; }
  [[nodiscard]] const RobotSensors& imu() const noexcept { return imu_; }
  [[nodiscard]] const StartPoses& start() const noexcept { return start_; }
  [[nodiscard]] std::uint64_t imu_samples() const noexcept { return imu_samples_; }
  [[nodiscard]] std::uint64_t rejected() const noexcept { return rejected_; }
  [[nodiscard]] std::uint64_t reports_dropped() const noexcept { return reports_dropped_; }

 private:
  static constexpr std::uint32_t kMaxValues = static_cast<std::uint32_t>(kReportValues<S> > kStartValues ? kReportValues<S> : kStartValues);

  explicit SensorsLink(std::unique_ptr<platform::UdpSocket> socket) : socket_(std::move(socket)) {}

  std::unique_ptr<platform::UdpSocket> socket_;
  std::array<std::uint8_t, kMessageHeaderBytes + 8 * kMaxValues + 1> datagram_{};
  std::array<double, kMaxValues> values_{};
  RobotSensors imu_;
  StartPoses start_;
  bool has_start_ = false, stop_ = false;
  std::uint64_t imu_samples_ = 0, rejected_ = 0, reports_dropped_ = 0;
};

}  // namespace ergolift::rt
