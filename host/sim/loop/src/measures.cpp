// Measures of the closed loop (measures.hpp, simulation.hpp).
#include "ergolift/sim/measures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "ergolift/sim/simulation.hpp"

namespace ergolift::sim {

namespace measures {

// Rotation vector of R (log map).
Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Signed distance of p to the boundary of the convex hull of `pts` (positive inside): the
// smallest signed distance to the hull's edge lines.
double hull_margin(std::vector<Eigen::Vector2d> pts, const Eigen::Vector2d& p) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // Andrew's monotone chain, CCW
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d e = (b - a).normalized();
    margin = std::min(margin, e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()));
  }
  return margin;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

}  // namespace measures

void measure_following(const std::vector<double>& z_robot, const std::vector<double>& z_person, double dt,
                     SimReport& rep) {
  const std::size_t n = std::min(z_robot.size(), z_person.size());
  rep.follow_lag_ms = std::numeric_limits<double>::quiet_NaN();
  rep.follow_error_max = 0.0;
  if (n == 0) return;
  double person_range = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dr = z_robot[k] - z_robot[0], dh = z_person[k] - z_person[0];
    person_range = std::max(person_range, std::abs(dh));
    rep.follow_error_max = std::max(rep.follow_error_max, std::abs(dr - dh));
  }
  if (person_range < 0.01) return;
  // The delay L (whole ticks, up to 1 s) that minimises the mean squared difference between
  // the robot's rise at t and the person's at t − L.
  const std::size_t max_lag = std::min<std::size_t>(n / 2, static_cast<std::size_t>(std::lround(1.0 / dt)));
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t lag = 0; lag <= max_lag; ++lag) {
    double sum = 0.0;
    for (std::size_t k = lag; k < n; ++k) {
      const double d = (z_robot[k] - z_robot[0]) - (z_person[k - lag] - z_person[0]);
      sum += d * d;
    }
    const double mse = sum / static_cast<double>(n - lag);
    if (mse < best) {
      best = mse;
      rep.follow_lag_ms = 1e3 * dt * static_cast<double>(lag);
    }
  }
}

}  // namespace ergolift::sim
