#pragma once
// The full problem: the coupled static problem (static_problem.hpp) over all its variables,
// postures and wrenches (111 on the paper scenario), handed to NLopt. Two objectives: the
// weighted torques under every constraint (SLSQP, AUGLAG with LBFGS), or the squared
// constraint residual alone, 1/2 |h|^2 + 1/2 |max(0, g)|^2 (the feasibility pass, LBFGS).
// solve_stages.hpp decides which runs when.
#include <nlopt.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "ergolift/planner/static_problem.hpp"

namespace ergolift::planner {

template <class S>
class FullProblem {
 public:
  using Problem = StaticProblem<S>;
  static constexpr int nx = Problem::nx;

  explicit FullProblem(Problem& problem) : problem_(problem) {}
  FullProblem(const FullProblem&) = delete;
  FullProblem& operator=(const FullProblem&) = delete;

  // NLopt's `alg` from x (clamped into the bounds); x gets the answer. With
  // `feasibility_only`, on the squared constraint residual. False when NLopt fails.
  bool run(nlopt_algorithm alg, Eigen::VectorXd& x, bool feasibility_only) {
    const PlannerSettings& settings = problem_.settings();
    nlopt_opt opt = nlopt_create(alg, nx);
    std::vector<double> lb, ub;
    problem_.bounds(lb, ub);
    nlopt_set_lower_bounds(opt, lb.data());
    nlopt_set_upper_bounds(opt, ub.data());
    nlopt_set_maxeval(opt, settings.max_evaluations);
    nlopt_opt local = nullptr;
    if (feasibility_only) {
      nlopt_set_min_objective(opt, &f_residual, this);
      nlopt_set_stopval(opt, 1e-20);
      nlopt_set_ftol_abs(opt, 1e-22);
      nlopt_set_xtol_rel(opt, 1e-12);
    } else {
      nlopt_set_min_objective(opt, &f_cost, this);
      const std::size_t n_eq = problem_.ceq().size(), n_in = problem_.cin().size();
      const std::vector<double> teq(n_eq, settings.nlopt_constraint_tolerance),
          tin(n_in, settings.nlopt_constraint_tolerance);
      nlopt_add_equality_mconstraint(opt, n_eq, &f_eq, this, teq.data());
      nlopt_add_inequality_mconstraint(opt, n_in, &f_in, this, tin.data());
      nlopt_set_ftol_rel(opt, 1e-10);
      nlopt_set_xtol_rel(opt, 1e-9);
      if (alg == NLOPT_AUGLAG) {
        local = nlopt_create(NLOPT_LD_LBFGS, nx);
        nlopt_set_ftol_rel(local, 1e-12);
        nlopt_set_xtol_rel(local, 1e-12);
        nlopt_set_maxeval(local, settings.max_evaluations);
        nlopt_set_local_optimizer(opt, local);
      }
    }
    double f = 0.0;
    std::vector<double> xv(x.data(), x.data() + nx);
    for (int k = 0; k < nx; ++k) xv[k] = std::clamp(xv[k], lb[k], ub[k]);
    const nlopt_result res = nlopt_optimize(opt, xv.data(), &f);
    nlopt_destroy(opt);
    if (local) nlopt_destroy(local);
    x = Eigen::Map<Eigen::VectorXd>(xv.data(), nx);
    return res > 0 || res == NLOPT_MAXEVAL_REACHED || res == NLOPT_ROUNDOFF_LIMITED;
  }

 private:
  // NLopt's callbacks: the cost, the equalities, the inequalities (rows with their Jacobians,
  // row-major), and the squared residual of the feasibility pass.
  static double f_cost(unsigned, const double* x, double* g, void* data) {
    Problem& p = static_cast<FullProblem*>(data)->problem_;
    p.evaluate(x);
    if (g) Eigen::Map<Eigen::VectorXd>(g, nx) = p.gradient();
    return p.cost();
  }
  static void f_eq(unsigned m, double* res, unsigned, const double* x, double* g, void* data) {
    Problem& p = static_cast<FullProblem*>(data)->problem_;
    p.evaluate(x);
    Eigen::Map<Eigen::VectorXd>(res, m) = p.ceq();
    if (g) Eigen::Map<Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(g, m, nx) = p.Jeq();
  }
  static void f_in(unsigned m, double* res, unsigned, const double* x, double* g, void* data) {
    Problem& p = static_cast<FullProblem*>(data)->problem_;
    p.evaluate(x);
    Eigen::Map<Eigen::VectorXd>(res, m) = p.cin();
    if (g) Eigen::Map<Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(g, m, nx) = p.Jin();
  }
  static double f_residual(unsigned, const double* x, double* g, void* data) {
    Problem& p = static_cast<FullProblem*>(data)->problem_;
    p.evaluate(x);
    const Eigen::VectorXd vin = p.cin().cwiseMax(0.0);
    if (g)
      Eigen::Map<Eigen::VectorXd>(g, nx) = p.Jeq().transpose() * p.ceq() + p.Jin().transpose() * vin;
    return 0.5 * (p.ceq().squaredNorm() + vin.squaredNorm());
  }

  Problem& problem_;
};

}  // namespace ergolift::planner
