#pragma once
// The projection of a point of the coupled static problem (static_problem.hpp) onto its
// constraints: Gauss-Newton on the equalities and the active inequalities. NLopt's answers
// come to the constraints only to about its tolerance (1e-7 in the scaled rows); this brings
// them to the planner's acceptance (1e-6 in SI units, in practice about 1e-10). The reduced
// problem's start uses it onto the poses of feet and hands alone. solve_stages.hpp calls it
// after every NLopt stage.
#include <Eigen/Dense>
#include <vector>

#include "ergolift/planner/static_problem.hpp"

namespace ergolift::planner {

// Gauss-Newton projection onto the equalities (and the cone rows at or beyond their bound),
// minimum-norm steps within the bounds: a variable that the step would push through its
// bound (and every fixed one, such as a point hold's moment) is held, and the step is
// recomputed on the others, so that clamping does not undo the projection.
// With `poses_only`, onto the poses of feet and hands alone, moving the postures alone: the
// reduced problem's feasibility stage.
template <class S>
void project(StaticProblem<S>& problem, Eigen::VectorXd& x, bool poses_only = false) {
  constexpr int nx = StaticProblem<S>::nx, ny = StaticProblem<S>::ny;
  const Eigen::VectorXd& ceq = problem.ceq();
  const Eigen::VectorXd& cin = problem.cin();
  const int n_pose_rows = problem.n_pose_rows();
  std::vector<double> lb, ub;
  problem.bounds(lb, ub);
  for (int it = 0; it < 8; ++it) {
    problem.evaluate(x.data());
    const double worst =
        poses_only ? ceq.head(n_pose_rows).cwiseAbs().maxCoeff() : problem.worst_scaled(x);
    if (worst < 1e-11) return;
    std::vector<int> active;
    for (int k = 0; k < cin.size() && !poses_only; ++k)
      if (cin(k) > -1e-9) active.push_back(k);
    const int n_eq = poses_only ? n_pose_rows : static_cast<int>(ceq.size());
    const int m = static_cast<int>(n_eq + active.size());
    Eigen::MatrixXd A(m, nx);
    Eigen::VectorXd b(m);
    A.topRows(n_eq) = problem.Jeq().topRows(n_eq);
    b.head(n_eq) = ceq.head(n_eq);
    for (std::size_t a = 0; a < active.size(); ++a) {
      A.row(n_eq + a) = problem.Jin().row(active[a]);
      b(n_eq + a) = cin(active[a]) + 1e-10;  // onto the bound, just inside
    }
    for (int k = 0; k < nx; ++k)
      if (lb[k] == ub[k] || (poses_only && k >= ny)) A.col(k).setZero();
    Eigen::VectorXd step;
    for (int pass = 0; pass < 2; ++pass) {
      const Eigen::MatrixXd AAt = A * A.transpose() + 1e-14 * Eigen::MatrixXd::Identity(m, m);
      step = A.transpose() * AAt.ldlt().solve(b);
      bool held = false;
      for (int k = 0; k < nx; ++k)
        if (step(k) != 0.0 && (x(k) - step(k) < lb[k] || x(k) - step(k) > ub[k])) {
          A.col(k).setZero();
          held = true;
        }
      if (!held) break;
    }
    x -= step;
    problem.clamp(x);
  }
}

}  // namespace ergolift::planner
