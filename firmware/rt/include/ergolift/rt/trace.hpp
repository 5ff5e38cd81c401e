#pragma once
// A hardware-in-loop trace: what the robot computer saw and did in a recorded run, as a
// folder of three files:
//
//   can.log          every frame on the drive buses, both directions, in candump -l format
//                    (as `candump -l any` on the robot computer records them);
//   cycles.csv       one row per control cycle: phase (hold|run), cycle, now_ns, then the
//                    sensor values of cycle_messages.hpp (visit_sensors), in columns the
//                    header names; numbers with 17 significant digits (exact doubles);
//   references.yaml  the robot's reference postures the controller ran with.
//
// `ergolift-rt run --can replay:DIR` feeds the drives' frames back cycle by cycle, runs the
// loop, and compares its command frames with the recorded ones (compare_commands).
// Reading and writing allocate; they are setup and offline work.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ergolift/platform/candump_log.hpp"
#include "ergolift/rt/cycle_messages.hpp"

namespace ergolift::rt {

struct CycleRow {
  Phase phase = Phase::hold;
  std::uint64_t cycle = 0;
  std::int64_t now_ns = 0;
  std::vector<double> values;
};

// Reads cycles.csv. `names` is the sensor layout the loop expects; a header that differs
// (another scenario's trace) is an error. False and one line "<path>:<line>: <what>".
bool read_cycles(const std::string& path, const std::vector<std::string>& names,
                 std::vector<CycleRow>& rows, std::string& error);
std::string format_cycles(const std::vector<std::string>& names, const std::vector<CycleRow>& rows);

// True for the frames a CANopen master sends (NMT, SYNC, receive PDOs, SDO requests).
bool is_command_frame(const can::Frame& f) noexcept;
// The frames of `bus` the master sent (`commands`) and the others (`feedback`).
void split_trace(const platform::CandumpLog& bus, platform::CandumpLog& feedback,
                 platform::CandumpLog& commands);

struct CommandComparison {
  std::size_t expected = 0, actual = 0, compared = 0;
  int torque_difference_max = 0;  // target torque, thousandths of rated torque
  bool match = false;
  std::string first_mismatch;     // one line, when !match
};

// Frame by frame: the same interface, identifier, flags, length and timestamp; in receive
// PDOs (single or packed) the controlword and mode bytes equal and each target torque
// within `torque_tolerance` counts; every other byte equal.
CommandComparison compare_commands(const platform::CandumpLog& expected,
                                   const platform::CandumpLog& actual, int torque_tolerance);

}  // namespace ergolift::rt
