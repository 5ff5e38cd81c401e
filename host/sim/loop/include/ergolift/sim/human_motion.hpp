#pragma once
// Where the simulated person's configuration q_H(t) comes from. The person is driven
// kinematically: the motion gives the base pose and the joint positions at any time; the
// loop differentiates it numerically (central differences) for ν_H and ν̇_H.
//
// Built-in motions: a path of poses from `low` (w = 0) to `high` (w = 1) — the nodes, evenly
// spaced in w, interpolated by a cubic spline (Eigen's SplineFitting: every base position
// coordinate, every joint, and the base orientation's rotation vector from the first
// node's) — travelled with minimum-jerk timing,
// w(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on each segment, so velocity and acceleration are zero at every
// stop. The spline matters: blending neighbouring nodes linearly made the path's velocity
// jump at every node, and the person's momentum rate spike there (the QP failed at the
// node crossings of a 0.35 → 0.75 m lift).
//   lift    hold `low` 1 s, rise to `high` in 3 s, hold 2 s                    (6 s)
//   updown  hold `low` 1 s, then twice: rise 3 s, hold 1 s, lower 3 s, hold 1 s (17 s)
//   cycles:N[:SEED]  hold `low` 1 s, then N cycles of rise, hold, lower, hold with the
//           person's timing varied (each rise and lowering 2.5–4 s, each hold 0.5–2 s,
//           the top at 80–100 % of the path, drawn from SEED, default 1): the long run
// `low` and `high` are the person's postures with the hands at the box's handles at its
// lowest and highest height; the nodes between keep the feet where they are.
//
// Recorded motion file (CSV): a header line `time,<joint>,<joint>,...` naming some or all
// of the person's joints (radians), then one line per sample, times strictly increasing,
// starting at 0. Joints not named keep the `low` posture's value; the base keeps the `low`
// posture's pose. Between samples the joints are interpolated with a cubic Hermite spline
// (Catmull–Rom slopes); after the last sample the last one is held.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <unsupported/Eigen/Splines>
#include <string>
#include <vector>

namespace ergolift::sim {

struct HumanPose {
  Eigen::Vector3d p_IB = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_IB = Eigen::Matrix3d::Identity();
  Eigen::VectorXd s;
};

class HumanMotion {
 public:
  virtual ~HumanMotion() = default;
  virtual HumanPose at(double t) const = 0;
  virtual double duration() const = 0;
};

// A path of poses travelled with minimum-jerk segments between stops (times strictly
// increasing, each stop a place w ∈ [0, 1] on the path).
class PathMotion final : public HumanMotion {
 public:
  struct Stop {
    double time;
    double w;
  };
  PathMotion(std::vector<HumanPose> nodes, std::vector<Stop> stops);
  HumanPose at(double t) const override;
  double duration() const override { return stops_.back().time; }
  // The pose at w on the path (nodes evenly spaced in w, the spline between them).
  HumanPose on_path(double w) const;

  static PathMotion lift(std::vector<HumanPose> nodes);
  static PathMotion up_and_down(std::vector<HumanPose> nodes, int cycles = 2);
  static PathMotion varied_cycles(std::vector<HumanPose> nodes, int cycles, unsigned seed);
  [[nodiscard]] const std::vector<Stop>& stops() const { return stops_; }

 private:
  std::vector<HumanPose> nodes_;
  std::vector<Stop> stops_;
  // Coordinates along the path: base position (3), rotation vector from the first node's
  // orientation (3), joints; one spline per coordinate, over w ∈ [0, 1].
  std::vector<Eigen::Spline<double, 1>> splines_;
};

// A recorded file (format above). Throws ergolift::InputError naming the file, the line and
// the field on bad input.
class RecordedMotion final : public HumanMotion {
 public:
  RecordedMotion(const std::string& path, const std::vector<std::string>& joint_names,
                 const HumanPose& rest);
  HumanPose at(double t) const override;
  double duration() const override { return time_.back(); }

 private:
  HumanPose rest_;
  std::vector<double> time_;
  std::vector<Eigen::VectorXd> s_;
};

double minimum_jerk(double tau);  // 0 at τ ≤ 0, 1 at τ ≥ 1

}  // namespace ergolift::sim
