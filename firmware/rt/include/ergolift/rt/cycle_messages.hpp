#pragma once
// What crosses between the simulator and the robot computer once per control cycle besides
// the drives' CAN frames, in lockstep (the simulator keeps the time):
//
//   sensors (simulator -> robot computer): what the robot computer's other inputs give it —
//     its base estimate, the box's pose and twist, and the person's state as it arrives over
//     DDS (host/stream) — everything of ControllerInputs except the robot's joints, which
//     come from the drives;
//   report (robot computer -> simulator): what the tick decided, for the simulator's measures.
//
// On the robot computer's own clock (`ergolift-rt run --clock realtime`, `ergolift sim
// --realtime`) nothing is in lockstep and the sensors are only what the robot's own sensors
// measure; the person's state comes over DDS and the base and the box are estimated:
//   imu (simulator -> robot computer, every simulated period): the base IMU's orientation
//     and angular velocity and the feet's measured normal forces (visit_imu);
//   start (simulator -> robot computer, until the controller runs): where the robot's base
//     and the box are at the start in the world frame (visit_start) — the localization a
//     lab does once, by placing the robot and the box at marked spots;
//   report (robot computer -> simulator, every cycle the controller ran): as above.
//
// Both are flat arrays of doubles whose layout the visit_* functions below fix for a
// generated scenario S; the same layout names the columns of a trace's cycles.csv
// (trace.hpp). A datagram is the 32-byte header below and the values, little-endian:
//
//   offset size
//   0      4    magic "ELLS"
//   4      1    version (1)
//   5      1    kind (MessageKind)
//   6      1    phase (Phase)
//   7      1    flags (report: bit 0 ready — every drive enabled, with fresh feedback)
//   8      8    cycle number
//   16     8    cycle time [ns] on the simulated clock
//   24     4    CAN frames the sender put on the tunnel since its previous message
//   28     4    number of values
//   32     8n   values (IEEE 754 binary64)
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "ergolift/can/frame.hpp"
#include "ergolift/control/io.hpp"

namespace ergolift::rt {

enum class MessageKind : std::uint8_t { sensors = 1, report = 2, imu = 3, start = 4 };
// hold: the simulated world waits for the robot computer (its drives are being enabled);
// run: the world runs and the controller ticks; stop: the run is over.
enum class Phase : std::uint8_t { hold = 0, run = 1, stop = 2 };

struct MessageHeader {
  MessageKind kind = MessageKind::sensors;
  Phase phase = Phase::hold;
  std::uint8_t flags = 0;
  std::uint64_t cycle = 0;
  std::int64_t now_ns = 0;
  std::uint32_t can_frames = 0;
  std::uint32_t n_values = 0;
};

inline constexpr std::size_t kMessageHeaderBytes = 32;
inline constexpr std::uint8_t kReady = 0x01;

// Calls f(name, pointer, count) for every field the simulator sends, in message order.
template <class S, class Inputs, class F>
void visit_sensors(Inputs& in, F&& f) {
  using Sizes = control::CoupledSizes<S>;
  f("time", &in.time, 1);
  f("robot.p_IB", in.q_robot.p_IB.data(), 3);
  f("robot.R_IB", in.q_robot.R_IB.data(), 9);
  f("robot.nu_base", in.nu_robot.data(), 6);
  f("human.p_IB", in.q_human.p_IB.data(), 3);
  f("human.R_IB", in.q_human.R_IB.data(), 9);
  f("human.s", in.q_human.s.data(), Sizes::nj_human);
  f("human.nu", in.nu_human.data(), Sizes::nv_human);
  f("human.shoe_wrenches", in.shoe_wrenches.data(), 6 * Sizes::n_contacts_human);
  f("human.momentum_rate", in.human_momentum_rate.data(), 6);
  f("human.timestamp", &in.human_timestamp, 1);
  f("object.p_IB", in.q_object.p_IB.data(), 3);
  f("object.R_IB", in.q_object.R_IB.data(), 9);
  f("object.nu", in.nu_object.data(), 6);
}

// Calls f(name, pointer, count) for every field of the report, in message order. Statuses
// and counts travel as doubles (exact below 2^53).
template <class S, class Report, class F>
void visit_report(Report& r, F&& f) {
  using Sizes = control::CoupledSizes<S>;
  f("tick_status", &r.tick_status, 1);
  f("qp_status", &r.qp_status, 1);
  f("qp_iterations", &r.qp_iterations, 1);
  f("tick_ns", &r.tick_ns, 1);
  f("drive_conditions", &r.drive_conditions, 1);
  f("drives_in_fault", &r.drives_in_fault, 1);
  f("torques_clamped", &r.torques_clamped, 1);
  f("psi", &r.out.psi, 1);
  f("psi_dot", &r.out.psi_dot, 1);
  f("s_des", r.out.s_des.data(), Sizes::nj_robot);
  f("p_object_des", r.out.p_object_des.data(), 3);
  f("object_position_error", r.out.object_position_error.data(), 3);
  f("object_orientation_error", r.out.object_orientation_error.data(), 3);
  f("p_com_des", r.out.p_com_des.data(), 3);
  f("wrenches", r.out.wrenches.data(), Sizes::n_wrench);
  f("tau_robot", r.out.tau_robot.data(), Sizes::nj_robot);
}

// What the robot's own sensors measure each period (MessageKind::imu).
struct RobotSensors {
  Eigen::Matrix3d R_IB = Eigen::Matrix3d::Identity();  // the base IMU's orientation
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();   // its angular velocity, base frame
  Eigen::Vector2d foot_normal_force = Eigen::Vector2d::Zero();  // robot feet, contacts' order
};
template <class F>
void visit_imu(RobotSensors& m, F&& f) {
  f("imu.R_IB", m.R_IB.data(), 9);
  f("imu.omega_B", m.omega_B.data(), 3);
  f("feet.normal_force", m.foot_normal_force.data(), 2);
}
inline constexpr int kImuValues = 14;

// The start's localization (MessageKind::start).
struct StartPoses {
  Eigen::Vector3d p_IB_robot = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_IB_robot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_IB_object = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_IB_object = Eigen::Matrix3d::Identity();
};
template <class F>
void visit_start(StartPoses& m, F&& f) {
  f("robot.p_IB", m.p_IB_robot.data(), 3);
  f("robot.R_IB", m.R_IB_robot.data(), 9);
  f("object.p_IB", m.p_IB_object.data(), 3);
  f("object.R_IB", m.R_IB_object.data(), 9);
}
inline constexpr int kStartValues = 24;

// The report's statuses as numbers beside the outputs they describe.
template <class S>
struct Report {
  control::ControllerOutputs<S> out;
  double tick_status = 0.0, qp_status = 0.0, qp_iterations = 0.0, tick_ns = 0.0;
  double drive_conditions = 0.0, drives_in_fault = 0.0, torques_clamped = 0.0;  // CycleResult's

  void from_outputs(const control::ControllerOutputs<S>& o) {
    out = o;
    tick_status = static_cast<double>(o.status);
    qp_status = static_cast<double>(o.qp_status);
    qp_iterations = o.qp_iterations;
    tick_ns = static_cast<double>(o.timings.total_ns);
  }
  // Writes the statuses back into `out`.
  void to_outputs() {
    out.status = static_cast<control::TickStatus>(static_cast<int>(tick_status));
    out.qp_status = static_cast<qp::QpStatus>(static_cast<int>(qp_status));
    out.qp_iterations = static_cast<int>(qp_iterations);
    out.timings.total_ns = static_cast<std::uint64_t>(tick_ns);
  }
};

// The layouts' sizes at compile time (the tests check them against the visits).
template <class S>
inline constexpr int kSensorValues = 56 + control::CoupledSizes<S>::nj_human +
                                     control::CoupledSizes<S>::nv_human +
                                     6 * control::CoupledSizes<S>::n_contacts_human;
template <class S>
inline constexpr int kReportValues =
    21 + 2 * control::CoupledSizes<S>::nj_robot + control::CoupledSizes<S>::n_wrench;
template <class S>
inline constexpr std::size_t kMaxMessageBytes =
    kMessageHeaderBytes + 8 * static_cast<std::size_t>(std::max(kSensorValues<S>, kReportValues<S>));

// Number of values of a visit_* layout.
template <class Visit>
constexpr int count_values(Visit visit) {
  int n = 0;
  visit([&n](const char*, const auto*, int count) { n += count; });
  return n;
}

template <class S>
int sensor_count() {
  control::ControllerInputs<S> in;
  return count_values([&](auto f) { visit_sensors<S>(in, f); });
}
template <class S>
int report_count() {
  Report<S> r;
  return count_values([&](auto f) { visit_report<S>(r, f); });
}

// Copies a layout's fields into `values` (pack) or back (unpack).
template <class Visit>
void pack(Visit visit, double* values) {
  int k = 0;
  visit([&](const char*, const double* p, int count) {
    for (int i = 0; i < count; ++i) values[k++] = p[i];
  });
}
template <class Visit>
void unpack(Visit visit, const double* values) {
  int k = 0;
  visit([&](const char*, double* p, int count) {
    for (int i = 0; i < count; ++i) p[i] = values[k++];
  });
}

// Column names of a layout: "name" for one value, "name[i]" for several.
template <class Visit>
std::vector<std::string> value_names(Visit visit) {
  std::vector<std::string> names;
  visit([&](const char* name, const auto*, int count) {
    if (count == 1) names.emplace_back(name);
    else
      for (int i = 0; i < count; ++i) names.push_back(std::string(name) + "[" + std::to_string(i) + "]");
  });
  return names;
}

// The datagram codec. encode returns the datagram's size; decode returns false for a
// datagram that is not a whole message of this version (wrong magic, version, size).
inline std::size_t encode_message(const MessageHeader& h, const double* values, std::uint8_t* out) {
  std::memcpy(out, "ELLS", 4);
  out[4] = 1;
  out[5] = static_cast<std::uint8_t>(h.kind);
  out[6] = static_cast<std::uint8_t>(h.phase);
  out[7] = h.flags;
  can::put_u32(out + 8, static_cast<std::uint32_t>(h.cycle));
  can::put_u32(out + 12, static_cast<std::uint32_t>(h.cycle >> 32));
  const auto now = static_cast<std::uint64_t>(h.now_ns);
  can::put_u32(out + 16, static_cast<std::uint32_t>(now));
  can::put_u32(out + 20, static_cast<std::uint32_t>(now >> 32));
  can::put_u32(out + 24, h.can_frames);
  can::put_u32(out + 28, h.n_values);
  for (std::uint32_t i = 0; i < h.n_values; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &values[i], 8);
    can::put_u32(out + kMessageHeaderBytes + 8 * i, static_cast<std::uint32_t>(bits));
    can::put_u32(out + kMessageHeaderBytes + 8 * i + 4, static_cast<std::uint32_t>(bits >> 32));
  }
  return kMessageHeaderBytes + 8 * std::size_t{h.n_values};
}

inline bool decode_message(const std::uint8_t* in, std::size_t size, MessageHeader& h,
                           double* values, std::uint32_t max_values) {
  if (size < kMessageHeaderBytes || std::memcmp(in, "ELLS", 4) != 0 || in[4] != 1) return false;
  h.kind = static_cast<MessageKind>(in[5]);
  h.phase = static_cast<Phase>(in[6]);
  h.flags = in[7];
  h.cycle = can::get_u32(in + 8) | (std::uint64_t{can::get_u32(in + 12)} << 32);
  h.now_ns = static_cast<std::int64_t>(can::get_u32(in + 16) | (std::uint64_t{can::get_u32(in + 20)} << 32));
  h.can_frames = can::get_u32(in + 24);
  h.n_values = can::get_u32(in + 28);
  if (in[5] < static_cast<std::uint8_t>(MessageKind::sensors) || in[5] > static_cast<std::uint8_t>(MessageKind::start) ||
      in[6] > 2 ||
      h.n_values > max_values || size != kMessageHeaderBytes + 8 * std::size_t{h.n_values})
    return false;
  for (std::uint32_t i = 0; i < h.n_values; ++i) {
    const std::uint64_t bits = can::get_u32(in + kMessageHeaderBytes + 8 * i) |
                               (std::uint64_t{can::get_u32(in + kMessageHeaderBytes + 8 * i + 4)} << 32);
    std::memcpy(&values[i], &bits, 8);
  }
  return true;
}

}  // namespace ergolift::rt
