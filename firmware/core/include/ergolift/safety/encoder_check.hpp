#pragma once
// Encoder plausibility: a joint position that moved, since the last cycle, further from the
// trapezoidal integral of its velocities than `tolerance` (rad) is a spike the joint's
// velocity cannot explain (a bit error, a glitching encoder). The position is replaced by
// that prediction for the tick, and the joint counted; the supervisor acts on a streak.
// Allocation-free.
#include <cmath>

#include <Eigen/Core>

namespace ergolift::safety {

template <int NJ>
class EncoderCheck {
 public:
  using Joints = Eigen::Matrix<double, NJ, 1>;

  explicit EncoderCheck(double tolerance = 0.02) noexcept : tolerance_(tolerance) {}

  // s and s_dot: this cycle's readings, `dt` since the last (s). Returns the joints replaced.
  int apply(Joints& s, const Joints& s_dot, double dt) noexcept {
    int replaced = 0;
    if (started_ && dt > 0.0)
      for (int j = 0; j < NJ; ++j) {
        const double predicted = last_s_(j) + 0.5 * (last_s_dot_(j) + s_dot(j)) * dt;
        if (!(std::abs(s(j) - predicted) <= tolerance_)) {
          s(j) = predicted;
          ++replaced;
        }
      }
    last_s_ = s;
    last_s_dot_ = s_dot;
    started_ = true;
    replaced_total_ += static_cast<unsigned long long>(replaced);
    return replaced;
  }

  void reset() noexcept { started_ = false; }
  [[nodiscard]] unsigned long long replaced() const noexcept { return replaced_total_; }

 private:
  double tolerance_;
  bool started_ = false;
  Joints last_s_ = Joints::Zero(), last_s_dot_ = Joints::Zero();
  unsigned long long replaced_total_ = 0;
};

}  // namespace ergolift::safety
