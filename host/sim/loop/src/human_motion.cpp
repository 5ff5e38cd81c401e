#include "ergolift/sim/human_motion.hpp"

#include "ergolift/parse_number.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "ergolift/scenario/scenario.hpp"

namespace ergolift::sim {

double minimum_jerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

PathMotion::PathMotion(std::vector<HumanPose> nodes, std::vector<Stop> stops)
    : nodes_(std::move(nodes)), stops_(std::move(stops)) {
  if (nodes_.empty() || stops_.empty()) throw std::invalid_argument("motion: no nodes or no stops");
  for (std::size_t i = 1; i < stops_.size(); ++i)
    if (!(stops_[i].time > stops_[i - 1].time)) throw std::invalid_argument("motion: stop times must increase");
  const int n = static_cast<int>(nodes_.size());
  if (n == 1) return;
  const int dims = 6 + static_cast<int>(nodes_.front().s.size());
  Eigen::MatrixXd x(dims, n);
  Eigen::RowVectorXd w(n);
  for (int k = 0; k < n; ++k) {
    const HumanPose& p = nodes_[k];
    w(k) = static_cast<double>(k) / (n - 1);
    const Eigen::AngleAxisd r(nodes_.front().R_IB.transpose() * p.R_IB);
    x.col(k) << p.p_IB, r.angle() * r.axis(), p.s;
  }
  const int degree = std::min(3, n - 1);
  for (int d = 0; d < dims; ++d)
    splines_.push_back(Eigen::SplineFitting<Eigen::Spline<double, 1>>::Interpolate(x.row(d), degree, w));
}

HumanPose PathMotion::on_path(double w) const {
  if (nodes_.size() == 1) return nodes_.front();
  w = std::clamp(w, 0.0, 1.0);
  const double x = w * static_cast<double>(nodes_.size() - 1);
  if (x == std::floor(x)) return nodes_[static_cast<std::size_t>(x)];  // exactly
  Eigen::VectorXd c(splines_.size());
  for (std::size_t d = 0; d < splines_.size(); ++d) c(static_cast<Eigen::Index>(d)) = splines_[d](w)(0);
  HumanPose p;
  p.p_IB = c.head<3>();
  const Eigen::Vector3d r = c.segment<3>(3);
  p.R_IB = nodes_.front().R_IB *
           (r.norm() > 0.0 ? Eigen::AngleAxisd(r.norm(), r / r.norm()).toRotationMatrix() : Eigen::Matrix3d::Identity());
  p.s = c.tail(c.size() - 6);
  return p;
}

HumanPose PathMotion::at(double t) const {
  if (t <= stops_.front().time) return on_path(stops_.front().w);
  for (std::size_t i = 1; i < stops_.size(); ++i)
    if (t < stops_[i].time) {
      const auto& a = stops_[i - 1];
      const auto& b = stops_[i];
      return on_path(a.w + (b.w - a.w) * minimum_jerk((t - a.time) / (b.time - a.time)));
    }
  return on_path(stops_.back().w);
}

PathMotion PathMotion::lift(std::vector<HumanPose> nodes) {
  return PathMotion(std::move(nodes), {{0.0, 0.0}, {1.0, 0.0}, {4.0, 1.0}, {6.0, 1.0}});
}

PathMotion PathMotion::up_and_down(std::vector<HumanPose> nodes, int cycles) {
  std::vector<Stop> s{{0.0, 0.0}, {1.0, 0.0}};
  double t = 1.0;
  for (int c = 0; c < cycles; ++c) {
    s.push_back({t += 3.0, 1.0});
    s.push_back({t += 1.0, 1.0});
    s.push_back({t += 3.0, 0.0});
    s.push_back({t += 1.0, 0.0});
  }
  return PathMotion(std::move(nodes), std::move(s));
}

PathMotion PathMotion::varied_cycles(std::vector<HumanPose> nodes, int cycles, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> travel(2.5, 4.0), hold(0.5, 2.0), top(0.8, 1.0);
  std::vector<Stop> s{{0.0, 0.0}, {1.0, 0.0}};
  double t = 1.0;
  for (int c = 0; c < cycles; ++c) {
    const double w = top(rng);
    s.push_back({t += travel(rng), w});
    s.push_back({t += hold(rng), w});
    s.push_back({t += travel(rng), 0.0});
    s.push_back({t += hold(rng), 0.0});
  }
  return PathMotion(std::move(nodes), std::move(s));
}

RecordedMotion::RecordedMotion(const std::string& path, const std::vector<std::string>& joints,
                               const HumanPose& rest)
    : rest_(rest) {
  std::ifstream in(path);
  if (!in) throw ergolift::InputError(path + ": cannot open the motion file");
  std::string line;
  if (!std::getline(in, line)) throw ergolift::InputError(path + ":1: empty motion file");
  std::vector<int> column;  // joint index per column after time
  {
    std::stringstream ss(line);
    std::string name;
    std::getline(ss, name, ',');
    if (name != "time") throw ergolift::InputError(path + ":1: the first column must be 'time'");
    while (std::getline(ss, name, ',')) {
      const auto it = std::find(joints.begin(), joints.end(), name);
      if (it == joints.end())
        throw ergolift::InputError(path + ":1: '" + name + "' is not a joint of the person's model");
      column.push_back(static_cast<int>(it - joints.begin()));
    }
  }
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) {
      double x = 0.0;
      if (!ergolift::parse_finite_number(cell, x))
        throw ergolift::InputError(path + ":" + std::to_string(n) + ": '" + cell + "' is not a number");
      v.push_back(x);
    }
    if (v.size() != column.size() + 1)
      throw ergolift::InputError(path + ":" + std::to_string(n) + ": " + std::to_string(v.size()) +
                                " values, the header has " + std::to_string(column.size() + 1));
    if (time_.empty() ? v[0] != 0.0 : !(v[0] > time_.back()))
      throw ergolift::InputError(path + ":" + std::to_string(n) + ": time " + cell +
                                " must start at 0 and increase");
    Eigen::VectorXd s = rest.s;
    for (std::size_t k = 0; k < column.size(); ++k) s(column[k]) = v[k + 1];
    time_.push_back(v[0]);
    s_.push_back(s);
  }
  if (time_.size() < 2) throw ergolift::InputError(path + ": the motion needs at least two samples");
}

HumanPose RecordedMotion::at(double t) const {
  HumanPose p = rest_;
  if (t <= 0.0) {
    p.s = s_.front();
    return p;
  }
  if (t >= time_.back()) {
    p.s = s_.back();
    return p;
  }
  const auto k = static_cast<std::size_t>(std::upper_bound(time_.begin(), time_.end(), t) - time_.begin()) - 1;
  const double t0 = time_[k], t1 = time_[k + 1], h = t1 - t0, u = (t - t0) / h;
  auto slope = [&](std::size_t i) -> Eigen::VectorXd {
    const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, time_.size() - 1);
    return (s_[b] - s_[a]) / (time_[b] - time_[a]);
  };
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  p.s = h00 * s_[k] + h10 * h * slope(k) + h01 * s_[k + 1] + h11 * h * slope(k + 1);
  return p;
}

}  // namespace ergolift::sim
