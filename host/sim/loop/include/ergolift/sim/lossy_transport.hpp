#pragma once
// A CAN transport that loses frames, for `ergolift sim --inject` (fault_injection.hpp): the
// robot computer's end of the in-memory bus.
#include <cstdint>
#include <random>

#include "ergolift/platform/transport.hpp"

namespace ergolift::sim {

// The robot computer's end of the in-memory CAN bus with frames lost: each with a
// probability (both ways), every frame of one bus for a number of cycles, or for good after
// an error frame reporting the bus off.
class LossyTransport final : public platform::Transport {
 public:
  explicit LossyTransport(platform::Transport& inner, unsigned seed = 7) : inner_(inner), rng_(seed) {}

  [[nodiscard]] std::size_t channel_count() const noexcept override { return inner_.channel_count(); }
  can::TransportStatus send(const can::Frame& frame) noexcept override {
    if (lost(frame)) {
      ++lost_;
      return can::TransportStatus::ok;  // sent, as far as the sender knows
    }
    return inner_.send(frame);
  }
  can::TransportStatus receive(can::Frame& frame) noexcept override {
    if (pending_error_) {
      pending_error_ = false;
      frame = can::Frame{};
      frame.flags = can::frame_flag::error;
      frame.id = can::error_class::bus_off;
      frame.bus = off_bus_;
      frame.length = 8;
      return can::TransportStatus::ok;
    }
    for (;;) {
      const can::TransportStatus s = inner_.receive(frame);
      if (s != can::TransportStatus::ok) return s;
      if (!lost(frame)) return s;
      ++lost_;
    }
  }

  void set_loss(double probability) { probability_ = probability; }
  void lose_bus(int bus, int cycles) {
    burst_bus_ = bus;
    burst_cycles_ = cycles;
  }
  void bus_off(int bus) {
    off_bus_ = static_cast<std::uint8_t>(bus);
    off_ = true;
    pending_error_ = true;
  }
  // The end of a cycle: the burst counts down.
  void end_cycle() {
    if (burst_cycles_ > 0) --burst_cycles_;
  }
  [[nodiscard]] std::uint64_t lost() const noexcept { return lost_; }

 private:
  bool lost(const can::Frame& f) noexcept {
    if (off_ && f.bus == off_bus_) return true;
    if (burst_cycles_ > 0 && f.bus == burst_bus_) return true;
    return probability_ > 0.0 && uniform_(rng_) < probability_;
  }

  platform::Transport& inner_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  double probability_ = 0.0;
  int burst_bus_ = -1, burst_cycles_ = 0;
  std::uint8_t off_bus_ = 0;
  bool off_ = false, pending_error_ = false;
  std::uint64_t lost_ = 0;
};

}  // namespace ergolift::sim
