#pragma once
// The order in which the problem forms are tried for one box height. First the reduced
// problem (anchored_problem.hpp: SLSQP over the joints, the wrenches from the static wrench
// QP at each posture); when it does not end feasible, the full problem (full_problem.hpp): a
// feasibility pass (LBFGS on the squared constraint residual), SLSQP, and AUGLAG+LBFGS when
// SLSQP does not end feasible. Every stage's answer goes through the projection
// (projection.hpp) and is checked here (residual_check.hpp), independently of NLopt's
// return code.
#include <nlopt.h>

#include <Eigen/Core>
#include <string>

#include "ergolift/planner/anchored_problem.hpp"
#include "ergolift/planner/full_problem.hpp"
#include "ergolift/planner/projection.hpp"
#include "ergolift/planner/reduced_problem.hpp"
#include "ergolift/planner/residual_check.hpp"
#include "ergolift/planner/static_problem.hpp"

namespace ergolift::planner {

// The problem forms of one coupled static problem, and the stages that run them.
template <class S>
struct SolveStages {
  StaticProblem<S>& problem;
  ReducedProblem<S>& reduced;
  AnchoredProblem<S>& anchored;
  FullProblem<S>& full;

  // From x at the current height; x gets the accepted posture, or the less infeasible answer
  // of the full problem's stages. `stage` names the stage that gave it ("none" when none is
  // feasible, and then false).
  bool run(Eigen::VectorXd& x, std::string& stage) {
    const double tolerance = problem.settings().tolerance;
    auto accepted = [&](const Eigen::VectorXd& y) {
      return check_residuals(problem, y).worst.value <= tolerance;
    };
    // The reduced problem: its feasibility stage places the feet and hands (the wrench QP
    // then finds the equilibrium, or says there is none), then SLSQP.
    if (problem.settings().reduced) {
      Eigen::VectorXd x_reduced = x;
      project(problem, x_reduced, true);
      // Where the wrench QP has no equilibrium there (a cold start: the nominal posture), the
      // full problem's feasibility stage gives the start.
      if (!reduced.has_equilibrium(x_reduced)) {
        x_reduced = x;
        full.run(NLOPT_LD_LBFGS, x_reduced, true);
        project(problem, x_reduced);
      }
      if (anchored.run(x_reduced)) {
        project(problem, x_reduced);
        if (accepted(x_reduced)) {
          x = x_reduced;
          stage = "reduced";
          return true;
        }
      }
    }
    // The full problem. Feasibility first, unless the start already is feasible.
    if (problem.worst_scaled(x) > 1e-8) {
      full.run(NLOPT_LD_LBFGS, x, true);
      project(problem, x);
    }
    Eigen::VectorXd x_slsqp = x;
    full.run(NLOPT_LD_SLSQP, x_slsqp, false);
    project(problem, x_slsqp);
    if (accepted(x_slsqp)) {
      x = x_slsqp;
      stage = "slsqp";
      return true;
    }
    Eigen::VectorXd x_aug = x;
    full.run(NLOPT_AUGLAG, x_aug, false);
    project(problem, x_aug);
    if (accepted(x_aug)) {
      x = x_aug;
      stage = "auglag";
      return true;
    }
    // Report the less infeasible of the two.
    x = problem.worst_scaled(x_aug) < problem.worst_scaled(x_slsqp) ? x_aug : x_slsqp;
    stage = "none";
    return false;
  }
};

}  // namespace ergolift::planner
