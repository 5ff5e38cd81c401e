#pragma once
// The suit's and the shoes' raw samples over DDS: topic names, history depths and the
// conversion of a measurement time to a header stamp (README.md, "The suit over DDS").
//
//   rt/suit/<sensor_frame>/imu     sensor_msgs/msg/Imu, frame_id the sensor's model frame:
//                                  orientation q_IS (inertial frame z up), angular velocity
//                                  omega_S and specific force acc_S in the sensor frame
//   rt/shoes/<ft_frame>/wrench     geometry_msgs/msg/WrenchStamped, frame_id the FT frame:
//                                  [f; tau] the ground applies, at the FT origin, FT axes
//
// Every sample of one suit frame carries the same header stamp (the frame's measurement
// time); that is how the subscriber puts the frame back together. QoS: best effort, volatile,
// keep last, no deadline (a reliable writer, as a ROS 2 driver may have, matches too).
#include <cmath>
#include <cstdint>
#include <string>

namespace ergolift::stream {

inline std::string suit_imu_topic(const std::string& sensor_frame) { return "rt/suit/" + sensor_frame + "/imu"; }
inline std::string shoe_wrench_topic(const std::string& ft_frame) { return "rt/shoes/" + ft_frame + "/wrench"; }

// Writers keep a few samples (a reader that matched late gets nothing older anyway); a
// reader keeps enough for a burst of a few frames should its thread be descheduled.
inline constexpr int kSuitWriterDepth = 4;
inline constexpr int kSuitReaderDepth = 32;

// Measurement time (s) to a stamp in ns, and back. The division back gives the time the
// publisher had bit for bit whenever t * 1e9 is an integer (e.g. frames at 100 Hz).
inline std::int64_t stamp_ns(double t) noexcept { return static_cast<std::int64_t>(std::llround(t * 1e9)); }
inline double stamp_time(std::int64_t ns) noexcept { return static_cast<double>(ns) / 1e9; }

// builtin_interfaces/Time: whole seconds (floor, so times before 0 work too) and the
// nanoseconds after them.
struct StampParts {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};
inline StampParts split_stamp(std::int64_t ns) noexcept {
  std::int64_t sec = ns / 1000000000, rest = ns % 1000000000;
  if (rest < 0) {
    rest += 1000000000;
    --sec;
  }
  return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(rest)};
}
inline std::int64_t join_stamp(std::int32_t sec, std::uint32_t nanosec) noexcept {
  return static_cast<std::int64_t>(sec) * 1000000000 + nanosec;
}

}  // namespace ergolift::stream
