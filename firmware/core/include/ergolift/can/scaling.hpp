#pragma once
// Conversion between a joint's SI quantities and its drive's CiA 402 units.
//
//   position   0x6064  encoder counts on the motor side, `counts_per_revolution` a turn
//   velocity   0x606C  counts per second
//   torque     0x6071 / 0x6077  thousandths of the motor's rated torque (0x6076)
//
// The joint turns 1/gear_ratio of the motor; `sign` (+1 or -1) gives the joint direction
// of a positive drive value; `offset` is the joint angle at zero counts:
//   q   = offset + sign * 2*pi * counts / (counts_per_revolution * gear_ratio)
//   tau = sign * gear_ratio * rated_torque * permille / 1000   (lossless gearbox)

#include <cmath>
#include <cstdint>
#include <limits>

namespace ergolift::can {

struct JointScaling {
  double counts_per_revolution = 1.0;  // motor encoder counts per motor turn
  double gear_ratio = 1.0;             // motor turns per joint turn
  double rated_torque = 1.0;           // motor rated torque [N m] (0x6076)
  double sign = 1.0;                   // +1 or -1
  double offset = 0.0;                 // joint angle at zero counts [rad]

  [[nodiscard]] constexpr double radians_per_count() const noexcept {
    return 2.0 * 3.14159265358979323846 / (counts_per_revolution * gear_ratio);
  }
  [[nodiscard]] constexpr double joint_newton_metres_per_permille() const noexcept {
    return gear_ratio * rated_torque / 1000.0;
  }

  // Drive to joint.
  [[nodiscard]] constexpr double position(std::int32_t counts) const noexcept {
    return offset + sign * radians_per_count() * static_cast<double>(counts);
  }
  [[nodiscard]] constexpr double velocity(std::int32_t counts_per_second) const noexcept {
    return sign * radians_per_count() * static_cast<double>(counts_per_second);
  }
  [[nodiscard]] constexpr double torque(std::int16_t permille) const noexcept {
    return sign * joint_newton_metres_per_permille() * static_cast<double>(permille);
  }

  // Joint to drive, rounded to nearest and saturated to the field; NaN gives 0.
  [[nodiscard]] std::int16_t torque_command(double tau) const noexcept {
    return saturate<std::int16_t>(sign * tau / joint_newton_metres_per_permille());
  }
  [[nodiscard]] std::int32_t position_counts(double q) const noexcept {
    return saturate<std::int32_t>(sign * (q - offset) / radians_per_count());
  }
  [[nodiscard]] std::int32_t velocity_counts(double qdot) const noexcept {
    return saturate<std::int32_t>(sign * qdot / radians_per_count());
  }

  // True when every factor is finite, positive where it must be, and sign is +-1.
  [[nodiscard]] bool valid() const noexcept {
    return std::isfinite(counts_per_revolution) && counts_per_revolution > 0.0 &&
           std::isfinite(gear_ratio) && gear_ratio > 0.0 && std::isfinite(rated_torque) &&
           rated_torque > 0.0 && (sign == 1.0 || sign == -1.0) && std::isfinite(offset);
  }

 private:
  template <typename Int>
  static Int saturate(double value) noexcept {
    if (!(value == value)) return 0;
    const double r = std::nearbyint(value);
    constexpr double lo = static_cast<double>(std::numeric_limits<Int>::min());
    constexpr double hi = static_cast<double>(std::numeric_limits<Int>::max());
    if (r <= lo) return std::numeric_limits<Int>::min();
    if (r >= hi) return std::numeric_limits<Int>::max();
    return static_cast<Int>(r);
  }
};

}  // namespace ergolift::can
