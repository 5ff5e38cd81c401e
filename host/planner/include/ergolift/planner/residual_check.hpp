#pragma once
// The check of every constraint of the coupled static problem (static_problem.hpp) at a
// point, in SI units and by name, whatever the solver returned (NLopt 2.7.1's SLSQP can
// report success at infeasible points). The posture planner accepts a posture when the worst
// residual is within PlannerSettings::tolerance, and reports the worst one when it is not.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>

#include "ergolift/planner/posture_result.hpp"
#include "ergolift/planner/static_problem.hpp"

namespace ergolift::planner {

// The worst residual of all constraints, and the worst of the poses and joint limits alone
// (m, rad).
struct ResidualCheck {
  Residual worst;
  Residual worst_geometric;
};

// How far v is outside the joint's position limits (0 inside).
inline double bound_violation(double v, const rbd::JointLimits& l) {
  return std::max({0.0, l.lower - v, v - l.upper});
}

// Every constraint at x (evaluates at x).
template <class S>
ResidualCheck check_residuals(StaticProblem<S>& problem, const Eigen::VectorXd& x) {
  using P = StaticProblem<S>;
  using Robot = typename P::Robot;
  using Human = typename P::Human;
  constexpr int nc = P::nc;
  problem.evaluate(x.data());
  ResidualCheck out;
  Residual& worst = out.worst;
  auto consider = [&](double v, const std::string& name, const char* unit) {
    if (v > worst.value) worst = Residual{v, name, unit};
    const std::string u(unit);
    if ((u == "m" || u == "rad") && v > out.worst_geometric.value)
      out.worst_geometric = Residual{v, name, unit};
  };
  static const char* const cone_rows[19] = {
      "friction in x", "friction in x", "friction in y", "friction in y",
      "centre of pressure in y", "centre of pressure in y", "centre of pressure in x",
      "centre of pressure in x", "yaw torque (min)", "yaw torque (min)", "yaw torque (min)",
      "yaw torque (min)", "yaw torque (max)", "yaw torque (max)", "yaw torque (max)",
      "yaw torque (max)", "minimum normal force", "torsional friction",
      "torsional friction"};
  const auto& rows = problem.equality_rows();
  const Eigen::VectorXd& ceq = problem.ceq();
  const Eigen::VectorXd& cin = problem.cin();
  for (std::size_t k = 0; k < rows.size(); ++k)
    consider(std::abs(ceq(k)) * rows[k].scale, rows[k].name, rows[k].unit);
  for (int i = 0; i < nc; ++i)
    for (int k = 0; k < 19; ++k)
      consider(cin(19 * i + k) * P::w_scale,
               std::string(S::contact_names[i]) + " contact wrench cone (" + cone_rows[k] + ")",
               "N");
  for (int j = 0; j < P::n_torques; ++j) {
    const bool robot = j < Robot::n_joints;
    const std::string name = robot ? std::string("robot joint ") + std::string(Robot::joint_names[j])
                                   : std::string("human joint ") +
                                         std::string(Human::joint_names[j - Robot::n_joints]);
    consider(std::max(cin(19 * nc + 2 * j), cin(19 * nc + 2 * j + 1)) * P::w_scale,
             name + " effort limit", "N m");
  }
  for (int j = 0; j < Robot::n_joints; ++j)
    consider(bound_violation(x(6 + j), Robot::joint_limits[j]),
             "robot joint limit of " + std::string(Robot::joint_names[j]), "rad");
  for (int j = 0; j < Human::n_joints; ++j)
    consider(bound_violation(x(P::ixH + 6 + j), Human::joint_limits[j]),
             "human joint limit of " + std::string(Human::joint_names[j]), "rad");
  return out;
}

}  // namespace ergolift::planner
