#pragma once
// Checks of recorded samples that do not stop a recording: a non-unit or NaN quaternion,
// a non-finite rate or wrench, a sensor missing from a frame, a timestamp that does not
// advance. Each makes the sample (or the whole frame, for time) unusable; the estimator
// keeps running on the rest. Counts and the first occurrence of each kind are kept.
#include <array>
#include <cstdint>
#include <string>

#include "ergolift/perception/recording.hpp"

namespace ergolift::perception {

enum class SampleIssue : std::uint8_t {
  sensor_missing = 0,        // the frame has no sample for the sensor
  quaternion_not_finite = 1,
  quaternion_not_unit = 2,   // | |q| - 1 | above the tolerance
  rate_not_finite = 3,       // angular velocity, acceleration or position not finite
  wrench_not_finite = 4,
  time_not_increasing = 5,   // the frame's timestamp is not after the previous frame's
  count = 6,
};

const char* to_string(SampleIssue issue) noexcept;

struct SampleDiagnostics {
  std::array<std::uint64_t, static_cast<int>(SampleIssue::count)> counts{};
  std::array<std::string, static_cast<int>(SampleIssue::count)> first;  // where it first happened
  std::uint64_t frames_checked = 0;
  std::uint64_t frames_dropped = 0;

  [[nodiscard]] std::uint64_t total() const noexcept;
  // One line per kind seen: "quaternion_not_unit: 3 (first: walk.rec:12 sensor pelvis_imu)".
  [[nodiscard]] std::string summary() const;
};

struct SampleCheckSettings {
  double quaternion_tolerance = 1e-3;  // accepted | |q| - 1 |; accepted ones are renormalised
};

// Checks one frame against the previous frame's time. Marks invalid samples
// (valid = false), renormalises nearly unit quaternions, and returns false if the frame as
// a whole must be skipped (time not increasing). `where` names the source for reports.
bool check_frame(RecordingFrame& frame, double previous_t, const Recording& recording,
                 const std::string& where, SampleDiagnostics& diagnostics,
                 const SampleCheckSettings& settings = {});

}  // namespace ergolift::perception
