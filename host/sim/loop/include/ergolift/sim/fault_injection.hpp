#pragma once
// The faults `ergolift sim --inject FAULT@TIME[,FAULT@TIME…]` injects into a run with the
// robot computer in the loop (`--drives memory`), each at its time (s from the start):
//
//   let_go:one|both          the person's hand(s) let go of the box (their welds off)
//   person_stop:S            the person's data stop for S s (the robot computer keeps the last)
//   person_nan:S             the person's data NaN for S s
//   can_loss:P               each CAN frame lost with probability P, both ways, from then on
//   can_burst:N[:BUS]        every frame of bus BUS (name; default the first) lost for N cycles
//   bus_off:BUS              bus BUS off for good (an error frame, then no traffic)
//   heartbeat_lost:JOINT     JOINT's drive stops sending heartbeats (it still works)
//   emcy:JOINT               JOINT's drive in fault with an EMCY (its torque zero)
//   qp_infeasible:N          the QP gives up without a solution for N ticks
//   encoder_spike:JOINT[:RAD] JOINT's encoder reads RAD (default 0.1) off for one cycle
//   overrun:MS               the robot computer misses MS ms of cycles (the drives keep
//                            their last torques), then runs late-flagged
//   heavy_box:KG             the world's box weighs KG (the controller's model does not know)
//
// Parsing throws ergolift::InputError naming the option, the entry and the field.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ergolift/platform/transport.hpp"
#include "ergolift/input_error.hpp"

namespace ergolift::sim {

enum class FaultKind : std::uint8_t {
  let_go,
  person_stop,
  person_nan,
  can_loss,
  can_burst,
  bus_off,
  heartbeat_lost,
  emcy,
  qp_infeasible,
  encoder_spike,
  overrun,
  heavy_box,
};

struct Fault {
  FaultKind kind = FaultKind::let_go;
  std::string text;      // as given
  double time = 0.0;     // s
  double value = 0.0;    // the numeric argument (duration s, probability, cycles, rad, ms, kg; let_go: hands)
  std::string target;    // a bus or a joint name
};

inline const char* fault_name(FaultKind k) {
  switch (k) {
    case FaultKind::let_go: return "let_go";
    case FaultKind::person_stop: return "person_stop";
    case FaultKind::person_nan: return "person_nan";
    case FaultKind::can_loss: return "can_loss";
    case FaultKind::can_burst: return "can_burst";
    case FaultKind::bus_off: return "bus_off";
    case FaultKind::heartbeat_lost: return "heartbeat_lost";
    case FaultKind::emcy: return "emcy";
    case FaultKind::qp_infeasible: return "qp_infeasible";
    case FaultKind::encoder_spike: return "encoder_spike";
    case FaultKind::overrun: return "overrun";
    case FaultKind::heavy_box: return "heavy_box";
  }
  return "?";
}

namespace detail {
inline double parse_number(const std::string& entry, const std::string& field, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(v))
    throw ergolift::InputError("--inject: '" + entry + "': " + field + " '" + text + "' is not a number");
  return v;
}
inline std::vector<std::string> split(const std::string& s, char c) {
  std::vector<std::string> out;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, c)) out.push_back(part);
  if (!s.empty() && s.back() == c) out.emplace_back();
  return out;
}
}  // namespace detail

// "NAME[:ARG[:ARG]]@TIME", comma-separated. Bus and joint names are checked by the run.
inline std::vector<Fault> parse_faults(const std::string& spec) {
  std::vector<Fault> faults;
  if (spec.empty()) return faults;
  for (const std::string& entry : detail::split(spec, ',')) {
    const auto at = entry.rfind('@');
    if (at == std::string::npos)
      throw ergolift::InputError("--inject: '" + entry + "' has no @TIME (FAULT@TIME, e.g. let_go:one@2.5)");
    Fault f;
    f.text = entry;
    f.time = detail::parse_number(entry, "the time", entry.substr(at + 1));
    if (f.time < 0.0) throw ergolift::InputError("--inject: '" + entry + "': the time is negative");
    const std::vector<std::string> parts = detail::split(entry.substr(0, at), ':');
    const std::string& name = parts[0];
    auto arg = [&](std::size_t i, const char* what) -> const std::string& {
      if (parts.size() <= i || parts[i].empty())
        throw ergolift::InputError("--inject: '" + entry + "': " + name + " needs " + what);
      return parts[i];
    };
    auto number = [&](std::size_t i, const char* what, double lo, double hi) {
      const double v = detail::parse_number(entry, what, arg(i, what));
      if (!(v >= lo && v <= hi))
        throw ergolift::InputError("--inject: '" + entry + "': " + std::string(what) + " " + arg(i, what) +
                                   " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      return v;
    };
    std::size_t max_parts = 2;
    if (name == "let_go") {
      f.kind = FaultKind::let_go;
      const std::string& hands = arg(1, "one or both");
      if (hands != "one" && hands != "both")
        throw ergolift::InputError("--inject: '" + entry + "': let_go takes one or both, not '" + hands + "'");
      f.value = hands == "one" ? 1 : 2;
    } else if (name == "person_stop") {
      f.kind = FaultKind::person_stop;
      f.value = number(1, "a duration in s", 1e-3, 1e4);
    } else if (name == "person_nan") {
      f.kind = FaultKind::person_nan;
      f.value = number(1, "a duration in s", 1e-3, 1e4);
    } else if (name == "can_loss") {
      f.kind = FaultKind::can_loss;
      f.value = number(1, "a probability", 0.0, 1.0);
    } else if (name == "can_burst") {
      f.kind = FaultKind::can_burst;
      f.value = std::round(number(1, "a number of cycles", 1, 1e6));
      if (parts.size() > 2) f.target = arg(2, "a bus name");
      max_parts = 3;
    } else if (name == "bus_off") {
      f.kind = FaultKind::bus_off;
      f.target = arg(1, "a bus name");
    } else if (name == "heartbeat_lost") {
      f.kind = FaultKind::heartbeat_lost;
      f.target = arg(1, "a joint name");
    } else if (name == "emcy") {
      f.kind = FaultKind::emcy;
      f.target = arg(1, "a joint name");
    } else if (name == "qp_infeasible") {
      f.kind = FaultKind::qp_infeasible;
      f.value = std::round(number(1, "a number of ticks", 1, 1e6));
    } else if (name == "encoder_spike") {
      f.kind = FaultKind::encoder_spike;
      f.target = arg(1, "a joint name");
      f.value = parts.size() > 2 ? number(2, "an offset in rad", -10.0, 10.0) : 0.1;
      max_parts = 3;
    } else if (name == "overrun") {
      f.kind = FaultKind::overrun;
      f.value = number(1, "a duration in ms", 1, 1e5);
    } else if (name == "heavy_box") {
      f.kind = FaultKind::heavy_box;
      f.value = number(1, "a mass in kg", 0.01, 1e3);
    } else {
      throw ergolift::InputError("--inject: '" + entry + "': '" + name +
                                 "' is not a fault (let_go, person_stop, person_nan, can_loss, can_burst, bus_off, "
                                 "heartbeat_lost, emcy, qp_infeasible, encoder_spike, overrun, heavy_box)");
    }
    if (parts.size() > max_parts)
      throw ergolift::InputError("--inject: '" + entry + "': " + name + " takes at most " + std::to_string(max_parts - 1) +
                                 " argument(s)");
    faults.push_back(f);
  }
  return faults;
}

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
