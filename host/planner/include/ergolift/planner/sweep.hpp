#pragma once
// A sweep of box heights, each posture warm-started from the previous one, and the
// references file that the controller's trajectory advancement reads (format: README.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ergolift/planner/posture_planner.hpp"
#include "ergolift/scenario/references.hpp"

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

inline Eigen::VectorXd vector_of(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

inline scenario::AgentReference agent_reference(const Eigen::Isometry3d& X_IB, const std::vector<double>& s,
                                                const std::vector<double>& tau) {
  scenario::AgentReference a;
  a.p_IB = X_IB.translation();
  a.R_IB = X_IB.linear();
  a.joints = vector_of(s);
  a.torques = vector_of(tau);
  return a;
}

}  // namespace detail

// The sweep's postures as the references file holds them: poses, both agents' joints and
// static torques, each contact's frame and wrench, the planner's cost and residual.
template <class S>
scenario::References references_of(const std::string& scenario_path, const PlannerSettings& settings,
                                   const std::vector<Posture>& postures) {
  scenario::References refs;
  refs.scenario = S::name;
  refs.scenario_file = scenario_path;
  refs.torque_weights = {{settings.torque_weight_robot, settings.torque_weight_human}};
  refs.poses = true;
  refs.robot_joints.assign(S::Robot::joint_names.begin(), S::Robot::joint_names.end());
  refs.human_joints.assign(S::Human::joint_names.begin(), S::Human::joint_names.end());
  for (const Posture& p : postures) {
    scenario::ReferencePosture r;
    r.height = p.result.height;
    r.cost = p.result.cost;
    r.residual = p.result.residual.value;
    r.p_box = p.X_box.translation();
    r.R_box = p.X_box.linear();
    r.robot = detail::agent_reference(p.X_IB_robot, p.s_robot, p.tau_robot);
    r.human = detail::agent_reference(p.X_IB_human, p.s_human, p.tau_human);
    for (int i = 0; i < S::n_contacts; ++i)
      r.contacts.push_back({std::string(S::contact_names[i]), p.X_contact[i].translation(), p.X_contact[i].linear(),
                            p.wrench[i]});
    refs.postures.push_back(std::move(r));
  }
  return refs;
}

// Writes the references file atomically; throws ergolift::InputError when it cannot.
template <class S>
void write_references(const std::string& path, const std::string& scenario_path,
                      const PlannerSettings& settings, const std::vector<Posture>& postures) {
  scenario::write_references(path, references_of<S>(scenario_path, settings, postures));
}

}  // namespace ergolift::planner
