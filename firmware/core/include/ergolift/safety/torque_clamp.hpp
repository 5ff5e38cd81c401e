#pragma once
// The last step before the drives: every joint torque the robot computer commands is
// clamped to its drive's effort limit (the model's `effort`; 0 or below: no limit given), a
// torque that is not a number becomes zero, and the change from the last command is limited
// to `rate_limit` effort limits per second (a step of the QP's solution — a contact switching,
// a recovery — reaches the gearbox as a ramp, not as a torque step). Each clamped joint is
// counted, so that a controller pushing against its limits shows in the run's figures instead
// of disappearing into the drives' own saturation. Allocation-free.
//
// The first command after start or reset() is not rate limited: before it the drives held no
// torque, and a robot standing on its feet needs its gravity torques at once.
#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace ergolift::safety {

template <class Robot>
class TorqueClamp {
 public:
  static constexpr int n = Robot::n_joints;
  using Torques = Eigen::Matrix<double, n, 1>;

  // rate_limit: effort limits per second (0 or below: none); period: s between commands.
  explicit TorqueClamp(double rate_limit = 0.0, double period = 0.001) noexcept
      : rate_step_(rate_limit > 0.0 && period > 0.0 ? rate_limit * period : 0.0) {
    for (int j = 0; j < n; ++j) limit_[static_cast<std::size_t>(j)] = Robot::joint_limits[j].effort;
  }

  // Clamps `tau` in place; returns the number of joints clamped to their effort limit or to
  // their rate (not-a-number included).
  int apply(Torques& tau) noexcept {
    int clamped = 0, rate_limited = 0;
    for (int j = 0; j < n; ++j) {
      const auto i = static_cast<std::size_t>(j);
      const double limit = limit_[i];
      if (std::isnan(tau(j))) {
        tau(j) = 0.0;
        ++clamped;
      } else if (limit > 0.0 && std::abs(tau(j)) > limit) {
        tau(j) = std::copysign(limit, tau(j));
        ++clamped;
      }
      if (started_ && limit > 0.0) {
        const double step = tau(j) - last_(j);
        rate_max_ = std::max(rate_max_, std::abs(step) / limit);
        const double max_step = rate_step_ * limit;
        if (max_step > 0.0 && std::abs(step) > max_step) {
          tau(j) = last_(j) + std::copysign(max_step, step);
          ++rate_limited;
        }
      }
    }
    last_ = tau;
    started_ = true;
    clamped_joints_ += static_cast<std::uint64_t>(clamped);
    clamped_ticks_ += clamped > 0;
    rate_limited_joints_ += static_cast<std::uint64_t>(rate_limited);
    rate_limited_ticks_ += rate_limited > 0;
    return clamped + rate_limited;
  }

  // The next command starts from the drives' zero torque again (they were disabled).
  void reset() noexcept { started_ = false; }

  [[nodiscard]] double limit(int j) const noexcept { return limit_[static_cast<std::size_t>(j)]; }
  [[nodiscard]] std::uint64_t clamped_joints() const noexcept { return clamped_joints_; }
  [[nodiscard]] std::uint64_t clamped_ticks() const noexcept { return clamped_ticks_; }
  [[nodiscard]] std::uint64_t rate_limited_joints() const noexcept { return rate_limited_joints_; }
  [[nodiscard]] std::uint64_t rate_limited_ticks() const noexcept { return rate_limited_ticks_; }
  // The largest change between two commands asked of any joint, in effort limits per command
  // (before the rate limit).
  [[nodiscard]] double largest_step() const noexcept { return rate_max_; }

 private:
  std::array<double, static_cast<std::size_t>(n)> limit_{};
  double rate_step_;  // effort limits per command
  Torques last_ = Torques::Zero();
  bool started_ = false;
  double rate_max_ = 0.0;
  std::uint64_t clamped_joints_ = 0, clamped_ticks_ = 0, rate_limited_joints_ = 0, rate_limited_ticks_ = 0;
};

}  // namespace ergolift::safety
