#pragma once
// A sweep of box heights, each posture warm-started from the previous one, and the
// references file that the controller's trajectory advancement reads (format: README.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ergolift/planner/posture_planner.hpp"
#include "ergolift/scenario/atomic_file.hpp"

namespace ergolift::planner {

// Everything the references file holds for one height.
struct Posture {
  PostureResult result;
  Eigen::Isometry3d X_IB_robot, X_IB_human, X_box;
  std::vector<double> s_robot, s_human, tau_robot, tau_human;
  std::vector<Eigen::Isometry3d> X_contact;       // each contact frame (hands and feet)
  std::vector<Eigen::Matrix<double, 6, 1>> wrench;  // on the agent, [f; tau], inertial axes
};

template <class S>
Posture decode(PosturePlanner<S>& planner, const PostureResult& r) {
  Posture p;
  p.result = r;
  planner.check(r.x);  // evaluates at r.x
  const auto& R = planner.robot();
  const auto& H = planner.human();
  p.X_IB_robot.setIdentity();
  p.X_IB_robot.linear() = R.q.R_IB;
  p.X_IB_robot.translation() = R.q.p_IB;
  p.X_IB_human.setIdentity();
  p.X_IB_human.linear() = H.q.R_IB;
  p.X_IB_human.translation() = H.q.p_IB;
  p.X_box = planner.box_pose();
  for (int j = 0; j < S::Robot::n_joints; ++j) p.s_robot.push_back(R.q.s(j));
  for (int j = 0; j < S::Human::n_joints; ++j) p.s_human.push_back(H.q.s(j));
  const Eigen::VectorXd tR = planner.torques_robot(), tH = planner.torques_human();
  p.tau_robot.assign(tR.data(), tR.data() + tR.size());
  p.tau_human.assign(tH.data(), tH.data() + tH.size());
  int kR = 0, kH = 0;
  for (int i = 0; i < S::n_contacts; ++i) {
    const bool robot = S::contacts[i].agent == control::Agent::robot;
    p.X_contact.push_back(robot ? R.X_contact[kR++] : H.X_contact[kH++]);
    p.wrench.push_back(planner.wrench(r.x, i));
  }
  return p;
}

// How the heights are started.
enum class SweepStart {
  // Two branches of local optima: one followed down from the top height's posture (solved
  // from the nominal one), then one up from the lowest height's, each height of the second
  // started from the answers kept below it; per height the cheaper of the two. Both ends
  // where the nominal start finds the cheap optima (the paper scenario: the top height's is
  // a third cheaper than the branch followed up from below), at two cold postures per sweep.
  both_ends,
  // From the previous heights and from the nominal posture at every height; the cheaper
  // answer wins. The best local optimum per height that these starts find, at one cold
  // posture per height. Neighbouring heights may sit on different branches, as with both_ends.
  warm_and_cold,
  // From the previous heights alone: one branch followed up the sweep, so that neighbouring
  // postures stay closer (the references the controller blends between; the arms still wander
  // along flat directions of the cost), in about half the time of both_ends.
  continuation,
};

namespace detail {

// Height k from the answers at the heights before it, extrapolated linearly in height (from
// the previous answer alone for the second height, and again when the extrapolated start
// fails), or from the nominal posture for k = 0.
template <class S>
PostureResult solve_continued(PosturePlanner<S>& planner, const std::vector<double>& heights,
                              std::size_t k, const std::vector<PostureResult>& before) {
  if (k == 0) return planner.solve(heights[0], nullptr);
  const Eigen::VectorXd& x1 = before[k - 1].x;
  if (k < 2 || heights[k - 1] == heights[k - 2]) return planner.solve(heights[k], &x1);
  const Eigen::VectorXd& x0 = before[k - 2].x;
  const Eigen::VectorXd start =
      x1 + (x1 - x0) * ((heights[k] - heights[k - 1]) / (heights[k - 1] - heights[k - 2]));
  PostureResult r = planner.solve(heights[k], &start);
  if (!r.feasible) {
    const double spent = r.seconds;
    const int evaluations = r.evaluations;
    r = planner.solve(heights[k], &x1);
    r.seconds += spent;
    r.evaluations += evaluations;
  }
  return r;
}

// `alternative` replaces `r` when it is feasible and cheaper; r keeps the time and the
// evaluations of both.
inline void keep_cheaper(PostureResult& r, PostureResult alternative) {
  alternative.seconds += r.seconds;
  alternative.evaluations += r.evaluations;
  if (alternative.feasible && (!r.feasible || alternative.cost < r.cost)) {
    r = std::move(alternative);
  } else {
    r.seconds = alternative.seconds;
    r.evaluations = alternative.evaluations;
  }
}

}  // namespace detail

// Solves every height in order; `progress` is called after each height in ascending order.
// Stops at the first infeasible height (its result is the last element, with feasible =
// false).
template <class S>
std::vector<Posture> sweep(PosturePlanner<S>& planner, const std::vector<double>& heights,
                           const std::function<void(int, const PostureResult&)>& progress = {},
                           SweepStart start_from = SweepStart::both_ends) {
  // both_ends: the branch down from the top first, its answers in ascending order.
  std::vector<PostureResult> down;
  if (start_from == SweepStart::both_ends && heights.size() > 1) {
    const std::vector<double> descending(heights.rbegin(), heights.rend());
    for (std::size_t k = 0; k < descending.size(); ++k) {
      down.push_back(detail::solve_continued(planner, descending, k, down));
      if (!down.back().feasible) break;
    }
    std::reverse(down.begin(), down.end());
    down.insert(down.begin(), heights.size() - down.size(), PostureResult{});
  }
  std::vector<PostureResult> kept;
  std::vector<Posture> out;
  for (std::size_t k = 0; k < heights.size(); ++k) {
    PostureResult r = detail::solve_continued(planner, heights, k, kept);
    // The problem is not convex: a warm start can settle in a worse local optimum than
    // another start. Keep the better of the two.
    if (!down.empty())
      detail::keep_cheaper(r, down[k]);
    else if (k > 0 && start_from == SweepStart::warm_and_cold)
      detail::keep_cheaper(r, planner.solve(heights[k], nullptr));
    kept.push_back(r);
    out.push_back(decode(planner, r));
    if (progress) progress(static_cast<int>(k), r);
    if (!r.feasible) break;
  }
  return out;
}

namespace detail {

inline std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(std::numeric_limits<double>::max_digits10) << v;
  return s.str();
}
inline std::string vec3(const Eigen::Vector3d& v) {
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}
inline std::string pose(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return "{position: " + vec3(X.translation()) + ", orientation: [" + num(q.w()) + ", " +
         num(q.x()) + ", " + num(q.y()) + ", " + num(q.z()) + "]}";
}
template <std::size_t N>
void named(std::ostream& o, const char* indent, const std::array<std::string_view, N>& names,
           const std::vector<double>& v) {
  for (std::size_t j = 0; j < N; ++j) o << indent << names[j] << ": " << num(v[j]) << "\n";
}

}  // namespace detail

// Writes the references file atomically (a temporary file in the same folder, then renamed).
// Throws ergolift::InputError when the file cannot be written.
template <class S>
void write_references(const std::string& path, const std::string& scenario_path,
                      const PlannerSettings& settings, const std::vector<Posture>& postures) {
  using detail::num;
  std::ostringstream o;
  o << "# Reference postures of the coupled static optimisation (ergolift plan).\n"
    << "# Format: host/planner/README.md. SI units, radians; poses in the inertial frame,\n"
    << "# orientations as quaternions [w, x, y, z].\n";
  o << "format: ergolift-references-1\n";
  o << "scenario: " << S::name << "\n";
  o << "scenario_file: \"" << scenario_path << "\"\n";
  o << "torque_weights: {robot: " << num(settings.torque_weight_robot)
    << ", human: " << num(settings.torque_weight_human) << "}\n";
  o << "postures:\n";
  for (const Posture& p : postures) {
    const PostureResult& r = p.result;
    o << "  - height: " << num(r.height) << "\n";
    o << "    cost: " << num(r.cost) << "\n";
    o << "    residual: " << num(r.residual.value) << "\n";
    o << "    box: " << detail::pose(p.X_box) << "\n";
    o << "    robot:\n      base: " << detail::pose(p.X_IB_robot) << "\n      joints:\n";
    detail::named(o, "        ", S::Robot::joint_names, p.s_robot);
    o << "      torques:\n";
    detail::named(o, "        ", S::Robot::joint_names, p.tau_robot);
    o << "    human:\n      base: " << detail::pose(p.X_IB_human) << "\n      joints:\n";
    detail::named(o, "        ", S::Human::joint_names, p.s_human);
    o << "      torques:\n";
    detail::named(o, "        ", S::Human::joint_names, p.tau_human);
    o << "    contacts:\n";
    for (int i = 0; i < S::n_contacts; ++i) {
      const auto& w = p.wrench[i];
      o << "      " << S::contact_names[i] << ": {frame: " << detail::pose(p.X_contact[i])
        << ", force: " << detail::vec3(w.head<3>()) << ", torque: " << detail::vec3(w.tail<3>())
        << "}\n";
    }
  }
  std::string error;
  if (!write_file_atomically(path, o.str(), error))
    throw ergolift::InputError(error + " (the references file)");
}

}  // namespace ergolift::planner
