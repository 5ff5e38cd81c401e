#pragma once
// The long run's figures (`--motion cycles:N`): at the end of every hold at the bottom of a
// cycle — the person back where the lift began — the trajectory parameter ψ, the box's
// height, the robot's joints and where its first foot stands, against the first such hold,
// and the process's resident memory; the controller's compute per tick over the first and the last tenth of the run.
// A loop that drifts shows in the first three; a leak or a slowing loop in the last two.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <unistd.h>

#include <Eigen/Core>

#include "ergolift/sim/human_motion.hpp"
#include "ergolift/sim/simulation.hpp"

namespace ergolift::sim {

class LongRunMeasures {
 public:
  // `checkpoints`: the times (s) at which the bottom holds end; `n_ticks`: the run's ticks.
  LongRunMeasures(std::vector<double> checkpoints, int n_ticks, double dt)
      : checkpoints_(std::move(checkpoints)), n_ticks_(n_ticks), dt_(dt) {
    tick_ms_.reserve(static_cast<std::size_t>(std::max(0, n_ticks)));
  }

  // Every tick: its compute time. True when tick k ends a bottom hold: sample() it then.
  bool tick(int k, double tick_ms) {
    tick_ms_.push_back(tick_ms);
    if (next_ >= checkpoints_.size() || (k + 1) * dt_ < checkpoints_[next_] - 1e-9) return false;
    ++next_;
    return true;
  }

  // p_foot: the robot's first foot's sole centre in the world.
  void sample(double psi, double box_height, const Eigen::VectorXd& s_robot, const Eigen::Vector3d& p_foot) {
    if (samples_ == 0) {
      psi0_ = psi;
      box0_ = box_height;
      s0_ = s_robot;
      foot0_ = p_foot;
    }
    ++samples_;
    psi_drift_ = std::max(psi_drift_, std::abs(psi - psi0_));
    box_drift_ = std::max(box_drift_, std::abs(box_height - box0_));
    posture_drift_ = std::max(posture_drift_, (s_robot - s0_).cwiseAbs().maxCoeff());
    foot_drift_ = std::max(foot_drift_, (p_foot - foot0_).head<2>().norm());
    last_psi_ = psi;
    last_box_ = box_height;
    const double rss = resident_mb();
    if (samples_ == 1) rss_first_ = rss;
    rss_last_ = rss;
    rss_max_ = std::max(rss_max_, rss);
  }

  void fill(SimReport& r) const {
    r.long_run = true;
    r.long_run_cycles = samples_;
    r.long_run_psi_at_bottom[0] = psi0_;
    r.long_run_psi_at_bottom[1] = last_psi_;
    r.long_run_psi_drift = psi_drift_;
    r.long_run_box_height_at_bottom[0] = box0_;
    r.long_run_box_height_at_bottom[1] = last_box_;
    r.long_run_box_height_drift = box_drift_;
    r.long_run_posture_drift = posture_drift_;
    r.long_run_foot_drift = foot_drift_;
    r.long_run_rss_mb[0] = rss_first_;
    r.long_run_rss_mb[1] = rss_last_;
    r.long_run_rss_mb[2] = rss_max_;
    const std::size_t tenth = tick_ms_.size() / 10;
    if (tenth > 0) {
      percentiles(tick_ms_.begin(), tick_ms_.begin() + static_cast<long>(tenth), r.long_run_tick_ms_first);
      percentiles(tick_ms_.end() - static_cast<long>(tenth), tick_ms_.end(), r.long_run_tick_ms_last);
    }
  }

 private:
  static double resident_mb() {
    long pages = 0, resident = 0;
    if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
      if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
      std::fclose(f);
    }
    return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
  }

  template <class It>
  static void percentiles(It begin, It end, double out[2]) {
    std::vector<double> v(begin, end);
    std::sort(v.begin(), v.end());
    out[0] = v[v.size() / 2];
    out[1] = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size())))];
  }

  std::vector<double> checkpoints_;
  int n_ticks_;
  double dt_;
  std::size_t next_ = 0;
  int samples_ = 0;
  double psi0_ = 0.0, box0_ = 0.0, last_psi_ = 0.0, last_box_ = 0.0;
  Eigen::VectorXd s0_;
  Eigen::Vector3d foot0_ = Eigen::Vector3d::Zero();
  double psi_drift_ = 0.0, box_drift_ = 0.0, posture_drift_ = 0.0, foot_drift_ = 0.0;
  double rss_first_ = 0.0, rss_last_ = 0.0, rss_max_ = 0.0;
  std::vector<double> tick_ms_;
};

// The ends of the holds at the bottom of a path motion's cycles (a stop at w = 0 after a stop
// at w = 0 that follows a rise), one tick before the person moves again.
inline std::vector<double> bottom_hold_ends(const std::vector<PathMotion::Stop>& stops, double dt) {
  std::vector<double> t;
  for (std::size_t i = 3; i < stops.size(); ++i)
    if (stops[i].w == 0.0 && stops[i - 1].w == 0.0 && stops[i - 2].w > 0.0) t.push_back(stops[i].time - dt);
  return t;
}

}  // namespace ergolift::sim
