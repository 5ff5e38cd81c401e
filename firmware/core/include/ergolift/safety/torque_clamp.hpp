#pragma once
// The last step before the drives: every joint torque the robot computer commands is
// clamped to its drive's effort limit (the model's `effort`; 0 or below: no limit given), and
// a torque that is not a number becomes zero. Each clamped joint is counted, so that a
// controller pushing against its limits shows in the run's figures instead of disappearing
// into the drives' own saturation. Allocation-free; a pure function of the command and the
// limits.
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

  TorqueClamp() noexcept {
    for (int j = 0; j < n; ++j) limit_[static_cast<std::size_t>(j)] = Robot::joint_limits[j].effort;
  }

  // Clamps `tau` in place; returns the number of joints clamped (not-a-number included).
  int apply(Torques& tau) noexcept {
    int clamped = 0;
    for (int j = 0; j < n; ++j) {
      const double limit = limit_[static_cast<std::size_t>(j)];
      if (std::isnan(tau(j))) {
        tau(j) = 0.0;
        ++clamped;
      } else if (limit > 0.0 && std::abs(tau(j)) > limit) {
        tau(j) = std::copysign(limit, tau(j));
        ++clamped;
      }
    }
    clamped_joints_ += static_cast<std::uint64_t>(clamped);
    clamped_ticks_ += clamped > 0;
    return clamped;
  }

  [[nodiscard]] double limit(int j) const noexcept { return limit_[static_cast<std::size_t>(j)]; }
  [[nodiscard]] std::uint64_t clamped_joints() const noexcept { return clamped_joints_; }
  [[nodiscard]] std::uint64_t clamped_ticks() const noexcept { return clamped_ticks_; }

 private:
  std::array<double, static_cast<std::size_t>(n)> limit_{};
  std::uint64_t clamped_joints_ = 0, clamped_ticks_ = 0;
};

}  // namespace ergolift::safety
