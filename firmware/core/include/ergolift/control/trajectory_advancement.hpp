#pragma once
// Trajectory advancement (paper, Section III-B): a free parameter psi in [0, n_ref] moves the
// robot's joint reference along the piecewise-linear path through the reference postures
//   s_des(psi) = s_i + Δs_i (psi - i),   i <= psi < i + 1,   Δs_i = s_{i+1} - s_i,
// with the right derivative  s_dot_des = Δs_i psi_dot. psi_dot is the least-squares
// solution of  a psi_dot = p_dot*,  p_dot* = p_dot_des + K (p_des - p),  where p is where
// the robot's hands are in the reference posture at psi and a = dp/dpsi (the paper's
// J_s Δs): the reference hands follow the person's hands plus an offset.
//
// p is the reference's, not the measured hands': the robot's hands hold the object, which
// follows the person's hands, so the measured hands track p_des to within the grasps'
// compliance whatever psi is, and K_track times that compliance (3000 × 1 mm = 3 m/s)
// would drive psi instead of the person's motion. On the reference the loop is the first-
// order system ė = −K e along a, whose explicit Euler step diverges for K Δt > 2 (the
// paper's 3000 at 1 kHz gives 3); the step uses the exact decay over one period instead,
// K_eff = (1 − exp(−K Δt)) / Δt, which equals K for K Δt ≪ 1 and is stable for every K.
// (The paper prints the segment as s_i + Δs_i (psi - i - 1); the path through the postures
// is the one above, which is continuous.)
//
// The references never ask a joint to move faster than its speed limit: on segment i,
// |psi_dot| <= min_j v_max,j / |Δs_i,j|. A person faster than that leaves the robot behind,
// which the supervisor's references watch sees; a path whose postures change branch
// between neighbours (1.7 rad of elbow for 4 cm of box) is followed slowly instead of
// flinging the robot through it.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace ergolift::control {

template <int NJ, int MaxPostures, int NTask>
class TrajectoryAdvancement {
 public:
  using Joints = Eigen::Matrix<double, NJ, 1>;
  using TaskVector = Eigen::Matrix<double, NTask, 1>;

  // Postures s_0 ... s_{n-1}; psi ranges over [0, n - 1].
  // After a hold, psi catches up with the person at no more than `catch_up_rate` (1/s)
  // until the step it asks for is within that rate again.
  bool configure(const std::array<Joints, MaxPostures>& postures, int n_postures, double gain,
                 double max_step, double catch_up_rate = 10.0) noexcept {
    if (n_postures < 1 || n_postures > MaxPostures || !(gain >= 0.0) || !(max_step > 0.0) ||
        !(catch_up_rate > 0.0))
      return false;
    catch_up_rate_ = catch_up_rate;
    catching_up_ = false;
    lowering_ = false;
    postures_ = postures;
    n_ = n_postures;
    gain_ = gain;
    max_step_ = max_step;
    psi_ = 0.0;
    psi_dot_ = 0.0;
    limit_joint_speeds(Joints::Constant(std::numeric_limits<double>::infinity()));
    return true;
  }

  // Per-joint speed limits of the references (rad/s, positive; infinity: none), after
  // configure().
  bool limit_joint_speeds(const Joints& v_max) noexcept {
    if (!(v_max.array() > 0.0).all()) return false;
    for (int i = 0; i + 1 < n_; ++i) {
      double rate = std::numeric_limits<double>::infinity();
      const Joints d = postures_[i + 1] - postures_[i];
      for (int j = 0; j < NJ; ++j)
        if (std::abs(d(j)) > 0.0) rate = std::min(rate, v_max(j) / std::abs(d(j)));
      rate_max_[i] = rate;
    }
    return true;
  }
  // The largest |psi_dot| on segment i.
  double rate_max(int i) const noexcept { return n_ < 2 ? 0.0 : rate_max_[std::clamp(i, 0, n_ - 2)]; }

  void reset(double psi) noexcept {
    psi_ = std::clamp(psi, 0.0, psi_max());
    psi_dot_ = 0.0;
    lowering_ = false;
  }

  double psi() const noexcept { return psi_; }
  double psi_dot() const noexcept { return psi_dot_; }
  double psi_max() const noexcept { return static_cast<double>(n_ - 1); }

  // The segment psi lies on; the last posture belongs to the last segment.
  int segment(double psi) const noexcept {
    if (n_ < 2) return 0;
    return std::clamp(static_cast<int>(std::floor(psi)), 0, n_ - 2);
  }

  Joints delta(double psi) const noexcept {
    if (n_ < 2) return Joints::Zero();
    const int i = segment(psi);
    return postures_[i + 1] - postures_[i];
  }

  Joints desired(double psi) const noexcept {
    if (n_ < 2) return postures_[0];
    const int i = segment(psi);
    return postures_[i] + delta(psi) * (psi - i);
  }

  Joints desired_rate() const noexcept { return delta(psi_) * psi_dot_; }

  // One tick with the references held where they are (the supervisor's hold): psi stays,
  // and the ticks after the hold catch up gently (a jump of the references to where the
  // person went meanwhile would saturate the drives).
  void hold() noexcept {
    psi_dot_ = 0.0;
    catching_up_ = true;
  }
  bool catching_up() const noexcept { return catching_up_; }

  // One tick of the controlled lowering: psi from where it was when the lowering began down
  // to 0 (the lowest reference posture) along a minimum-jerk quintic that starts at psi's
  // rate of that tick with zero acceleration and ends at rest, taking `full_range_time`
  // (s) for the whole range psi_max → 0 (proportionally less from lower, at least
  // 0.2 s): bounded jerk, so the box goes down without a jolt to the person still holding it.
  void lower(double full_range_time, double dt) noexcept {
    if (!lowering_) {
      lowering_ = true;
      lower_t_ = 0.0;
      lower_psi0_ = psi_;
      lower_rate0_ = psi_dot_;
      const double fraction = psi_max() > 0.0 ? psi_ / psi_max() : 0.0;
      lower_T_ = std::max(0.2, full_range_time * fraction);
    }
    // The sum of the ticks' dt falls short of T by rounding: within half a tick is the end.
    lower_t_ = lower_t_ + dt >= lower_T_ - 0.5 * dt ? lower_T_ : lower_t_ + dt;
    // psi(t) = psi0 + v0 t + c3 t^3 + c4 t^4 + c5 t^5 with psi(T) = 0, psi'(T) = psi''(T) = 0.
    const double T = lower_T_, t = lower_t_, d = -lower_psi0_ - lower_rate0_ * T;
    const double c3 = (10.0 * d + 4.0 * lower_rate0_ * T) / (T * T * T);
    const double c4 = (-15.0 * d - 7.0 * lower_rate0_ * T) / (T * T * T * T);
    const double c5 = (6.0 * d + 3.0 * lower_rate0_ * T) / (T * T * T * T * T);
    const double next = std::clamp(lower_psi0_ + lower_rate0_ * t + c3 * t * t * t + c4 * t * t * t * t +
                                       c5 * t * t * t * t * t,
                                   0.0, psi_max());
    psi_dot_ = dt > 0.0 ? (next - psi_) / dt : 0.0;
    psi_ = next;
    catching_up_ = true;
  }
  bool lowering() const noexcept { return lowering_; }
  bool lowered() const noexcept { return lowering_ && lower_t_ >= lower_T_; }

  // One tick: the tangent a = dp/dpsi of the hands' positions p along the path at psi,
  // their desired positions and velocities. Returns psi_dot.
  double step(const TaskVector& a, const TaskVector& p, const TaskVector& p_des,
              const TaskVector& p_dot_des, double dt) noexcept {
    if (n_ < 2 || !(dt > 0.0)) {
      psi_dot_ = 0.0;
      return 0.0;
    }
    const double gain = -std::expm1(-gain_ * dt) / dt;
    const TaskVector p_dot_star = p_dot_des + gain * (p_des - p);
    const double aa = a.squaredNorm();
    double rate = aa > 1e-12 ? a.dot(p_dot_star) / aa : 0.0;  // a† p_dot*
    if (!std::isfinite(rate)) rate = 0.0;
    double step = std::clamp(rate * dt, -max_step_, max_step_);
    if (catching_up_) {
      const double limit = catch_up_rate_ * dt;
      if (std::abs(step) <= limit) catching_up_ = false;
      step = std::clamp(step, -limit, limit);
    }
    // The segment the step leaves from (going down from a knot, the one below) and, if it
    // crosses a knot, the one it enters.
    const int from = step < 0.0 && psi_ == std::floor(psi_) ? segment(psi_) - 1 : segment(psi_);
    const int to = step < 0.0 ? segment(std::max(psi_ + step, 0.0)) : segment(psi_ + step);
    const double limit = std::min(rate_max(from), rate_max(to)) * dt;
    step = std::clamp(step, -limit, limit);
    const double next = std::clamp(psi_ + step, 0.0, psi_max());
    psi_dot_ = (next - psi_) / dt;
    psi_ = next;
    return psi_dot_;
  }

 private:
  std::array<Joints, MaxPostures> postures_{};
  std::array<double, MaxPostures> rate_max_{};
  int n_ = 0;
  double gain_ = 0.0;
  double max_step_ = 0.5;
  double psi_ = 0.0;
  double psi_dot_ = 0.0;
  double catch_up_rate_ = 10.0;
  bool catching_up_ = false;
  bool lowering_ = false;
  double lower_t_ = 0.0, lower_T_ = 0.0, lower_psi0_ = 0.0, lower_rate0_ = 0.0;
};

}  // namespace ergolift::control
