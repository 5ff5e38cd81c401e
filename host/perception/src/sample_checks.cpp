#include "ergolift/perception/sample_checks.hpp"

#include <cmath>

namespace ergolift::perception {
namespace {

void note(SampleDiagnostics& d, SampleIssue issue, const std::string& where) {
  const int i = static_cast<int>(issue);
  if (d.counts[i]++ == 0) d.first[i] = where;
}

}  // namespace

const char* to_string(SampleIssue issue) noexcept {
  switch (issue) {
    case SampleIssue::sensor_missing: return "sensor_missing";
    case SampleIssue::quaternion_not_finite: return "quaternion_not_finite";
    case SampleIssue::quaternion_not_unit: return "quaternion_not_unit";
    case SampleIssue::rate_not_finite: return "rate_not_finite";
    case SampleIssue::wrench_not_finite: return "wrench_not_finite";
    case SampleIssue::time_not_increasing: return "time_not_increasing";
    default: return "unknown";
  }
}

std::uint64_t SampleDiagnostics::total() const noexcept {
  std::uint64_t n = 0;
  for (auto c : counts) n += c;
  return n;
}

std::string SampleDiagnostics::summary() const {
  std::string s;
  for (int i = 0; i < static_cast<int>(SampleIssue::count); ++i)
    if (counts[i] > 0)
      s += std::string(to_string(static_cast<SampleIssue>(i))) + ": " + std::to_string(counts[i]) +
           " (first: " + first[i] + ")\n";
  return s;
}

bool check_frame(RecordingFrame& frame, double previous_t, const Recording& rec,
                 const std::string& where, SampleDiagnostics& d, const SampleCheckSettings& settings) {
  ++d.frames_checked;
  if (!(frame.t > previous_t)) {
    note(d, SampleIssue::time_not_increasing,
         where + " t = " + std::to_string(frame.t) + " after " + std::to_string(previous_t));
    ++d.frames_dropped;
    return false;
  }
  for (std::size_t i = 0; i < frame.imus.size(); ++i) {
    ImuSample& s = frame.imus[i];
    const std::string name = i < rec.sensor_frames.size() ? rec.sensor_frames[i] : std::to_string(i);
    if (!s.valid) {
      note(d, SampleIssue::sensor_missing, where + " sensor " + name);
      continue;
    }
    if (!s.q_IS.coeffs().allFinite()) {
      note(d, SampleIssue::quaternion_not_finite, where + " sensor " + name);
      s.valid = false;
      continue;
    }
    const double n = s.q_IS.norm();
    if (std::abs(n - 1.0) > settings.quaternion_tolerance) {
      note(d, SampleIssue::quaternion_not_unit, where + " sensor " + name + " |q| = " + std::to_string(n));
      s.valid = false;
      continue;
    }
    s.q_IS.coeffs() /= n;
    if (!s.omega_S.allFinite() || !s.acc_S.allFinite() || (s.has_position && !s.p_IS.allFinite())) {
      note(d, SampleIssue::rate_not_finite, where + " sensor " + name);
      s.valid = false;
    }
  }
  for (std::size_t i = 0; i < frame.shoes.size(); ++i) {
    ShoeSample& s = frame.shoes[i];
    if (s.valid && !(s.wrench_front.allFinite() && s.wrench_rear.allFinite())) {
      note(d, SampleIssue::wrench_not_finite,
           where + " shoe " + (i < rec.shoes.size() ? rec.shoes[i].name : std::to_string(i)));
      s.valid = false;
    }
  }
  return true;
}

}  // namespace ergolift::perception
