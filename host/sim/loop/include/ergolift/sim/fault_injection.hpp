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
//   peer_garbage:N           (--drives udp) N malformed datagrams from the simulator's own
//                            socket, the robot computer's peer, before each cycle's message
//   ref_jump:M[:S]           the person's data jump M m forward (inertial x; the robot's
//                            references, the person's hands, with them) for S s (default: for
//                            good) while the person and the box stay where they are
//
// Parsing throws ergolift::InputError naming the option, the entry and the field.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "ergolift/input_error.hpp"
#include "ergolift/parse_number.hpp"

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
  ref_jump,
  peer_garbage,
};

struct Fault {
  FaultKind kind = FaultKind::let_go;
  std::string text;      // as given
  double time = 0.0;     // s
  double value = 0.0;    // the numeric argument (duration s, probability, cycles, rad, ms, kg, m; let_go: hands)
  double duration = -1.0;  // s (ref_jump; negative: for good)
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
    case FaultKind::ref_jump: return "ref_jump";
    case FaultKind::peer_garbage: return "peer_garbage";
  }
  return "?";
}

namespace detail {
inline double parse_number(const std::string& entry, const std::string& field, const std::string& text) {
  double v = 0.0;
  if (!ergolift::parse_finite_number(text, v))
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
    } else if (name == "ref_jump") {
      f.kind = FaultKind::ref_jump;
      f.value = number(1, "a distance in m", -10.0, 10.0);
      if (parts.size() > 2) f.duration = number(2, "a duration in s", 1e-3, 1e4);
      max_parts = 3;
    } else if (name == "peer_garbage") {
      f.kind = FaultKind::peer_garbage;
      f.value = std::round(number(1, "a number of datagrams per cycle", 1, 100));
    } else {
      throw ergolift::InputError("--inject: '" + entry + "': '" + name +
                                 "' is not a fault (let_go, person_stop, person_nan, can_loss, can_burst, bus_off, "
                                 "heartbeat_lost, emcy, qp_infeasible, encoder_spike, overrun, heavy_box, ref_jump, peer_garbage)");
    }
    if (parts.size() > max_parts)
      throw ergolift::InputError("--inject: '" + entry + "': " + name + " takes at most " + std::to_string(max_parts - 1) +
                                 " argument(s)");
    faults.push_back(f);
  }
  return faults;
}

}  // namespace ergolift::sim
