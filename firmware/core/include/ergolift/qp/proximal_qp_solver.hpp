#pragma once
// DenseQpSolver for problems whose Hessian is tiny against the rest of the data, such as an
// LP written as a QP with H = 1e-30·I: the proximal point method around the dual solver.
//
// Why: the dual method starts from the unconstrained minimiser −H⁻¹g, 1e30 away from
// bounds of ±10, and every step back towards the constraints loses the digits of that
// distance; such a problem comes out "infeasible" or uncertified (numerical_failure). The
// proximal subproblem around a centre c,
//     minimise ½xᵀ(H + ρI)x + (g − ρc)ᵀx   subject to the same constraints,
// has its unconstrained minimiser within ‖g‖/ρ of c. Its solution is the next centre; the
// fixed point solves the original problem (Rockafellar, SIAM J. Control Optim. 14, 1976),
// after finitely many steps when the solution is a vertex, as an LP's is. At x = c the
// subproblem's multipliers are the original's, so the answer is certified by the original
// problem's KKT residuals like any other.
//
// The plain solve runs first; only if it reports infeasible or numerical_failure do the
// proximal steps run. A well-scaled problem therefore gets DenseQpSolver's answer bit for
// bit, and the controller's tick never pays for the steps. An infeasible subproblem means
// infeasible constraints (its objective is well scaled and plays no part in feasibility).
//
// The weight ρ: a step moves x by up to ‖g‖/ρ, and the subproblem loses about
// log10(‖g‖/(ρD)) digits on its way back, D being the size of the region (the largest finite
// bound or right-hand side, at least 1). The steps start at ρ₀ = max(largest |H_ii|, ‖g‖∞/D)
// and divide ρ by 10 after each answer, down to ρ₀·1e-6: with a fixed ρ₀ the centre crawls
// along the faces (100 steps left a random LP of the paper's size at a residual of 4e-6);
// the first steps find the region, the later ones the vertex. A subproblem that fails with
// a reduced ρ is solved again from the same centre with ρ ten times larger; only at ρ₀ is
// its status the answer. The steps go on until the original problem's residuals are a
// hundredth of the certificate's tolerance (the stationarity residual ρ‖x − c‖ of a step
// within the tolerance is gone one step later); after max_proximal_steps, an answer within
// the tolerance is still optimal.
//
// Memory: a copy of the problem and one more result, fixed size unless a size is dynamic
// (host tools; construct with the sizes). solve() never allocates for fixed sizes.

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "ergolift/qp/dense_qp_solver.hpp"
#include "ergolift/qp/kkt.hpp"
#include "ergolift/qp/problem.hpp"
#include "ergolift/qp/result.hpp"
#include "ergolift/qp/status.hpp"

namespace ergolift::qp {

template <int N, int NEq, int NIneq>
class ProximalQpSolver {
 public:
  using ProblemType = Problem<N, NEq, NIneq>;
  using ResultType = Result<N, NEq, NIneq>;

  ProximalQpSolver() noexcept = default;
  ProximalQpSolver(int n, int n_eq, int n_ineq) : solver_(n, n_eq, n_ineq) {
    subproblem_.resize(n, n_eq, n_ineq);
    step_.resize(n, n_eq, n_ineq);
    centre_.setZero(n);
  }

  // The inner solver's settings: every solve, plain or proximal, uses them.
  Settings& settings() noexcept { return solver_.settings(); }
  // Proximal steps a solve may take before it reports iteration_limit.
  int max_proximal_steps = 100;

  QpStatus solve(const ProblemType& p, ResultType& result) noexcept {
    proximal_steps_ = 0;
    rho_ = 0.0;
    const QpStatus plain = solver_.solve(p, result);
    if (plain != QpStatus::infeasible && plain != QpStatus::numerical_failure) return plain;
    return solve_proximally(p, result);
  }

  // Steps taken by the last solve (0: the plain solve answered) and the last step's ρ.
  [[nodiscard]] int proximal_steps() const noexcept { return proximal_steps_; }
  [[nodiscard]] double rho() const noexcept { return rho_; }

 private:
  QpStatus solve_proximally(const ProblemType& p, ResultType& result) noexcept {
    const double rho_start = proximal_weight(p);
    const double rho_floor = std::max(p.H.diagonal().cwiseAbs().maxCoeff(), 1e-6 * rho_start);
    rho_ = rho_start;
    subproblem_ = p;
    // Any centre converges; the origin clamped into the bounds starts next to them.
    centre_ = p.lx.cwiseMax(0.0).cwiseMin(p.ux);
    bool warm = false;
    int iterations = result.iterations;
    double last_residual = std::numeric_limits<double>::infinity();
    for (int k = 0; k < max_proximal_steps; ++k) {
      subproblem_.H.diagonal() = p.H.diagonal().array() + rho_;
      subproblem_.g = p.g - rho_ * centre_;
      const QpStatus status = warm ? solver_.solve(subproblem_, step_.active_set, step_)
                                   : solver_.solve(subproblem_, step_);
      ++proximal_steps_;
      iterations += step_.iterations;
      if (status != QpStatus::optimal) {
        if (!(rho_ < rho_start)) return report(p, result, status, iterations);
        rho_ = std::min(10.0 * rho_, rho_start);
        warm = false;
        continue;
      }
      const KktResiduals kkt = compute_kkt_residuals(p, step_.x, step_.y_eq, step_.y, step_.y_x);
      last_residual = kkt.max();
      if (last_residual <= 0.01 * solver_.settings().certificate_tolerance) {
        return report(p, result, QpStatus::optimal, iterations);
      }
      centre_ = step_.x;
      rho_ = std::max(0.1 * rho_, rho_floor);
      warm = true;
    }
    const bool certified = last_residual <= solver_.settings().certificate_tolerance;
    return report(p, result, certified ? QpStatus::optimal : QpStatus::iteration_limit, iterations);
  }

  [[nodiscard]] static double proximal_weight(const ProblemType& p) noexcept {
    double distance = 1.0;
    const auto widen = [&distance](const auto& v) {
      for (Eigen::Index i = 0; i < v.size(); ++i) {
        if (std::isfinite(v(i))) distance = std::max(distance, std::abs(v(i)));
      }
    };
    widen(p.lx);
    widen(p.ux);
    widen(p.l);
    widen(p.u);
    widen(p.b_eq);
    const double largest_diagonal = p.H.diagonal().cwiseAbs().maxCoeff();
    const double gradient = p.g.size() == 0 ? 0.0 : p.g.template lpNorm<Eigen::Infinity>();
    const double rho = std::max(largest_diagonal, gradient / distance);
    return std::isnormal(rho) ? rho : 1.0;
  }

  // The last step's answer as the original problem's: its residuals and objective.
  QpStatus report(const ProblemType& p, ResultType& result, QpStatus status,
                  int iterations) noexcept {
    result.status = status;
    result.x = step_.x;
    result.y_eq = step_.y_eq;
    result.y = step_.y;
    result.y_x = step_.y_x;
    result.active_set = step_.active_set;
    result.iterations = iterations;
    if (status == QpStatus::invalid_input) {
      result.kkt = KktResiduals{};
      result.objective = step_.objective;
    } else {
      result.kkt = compute_kkt_residuals(p, result.x, result.y_eq, result.y, result.y_x);
      result.objective = p.objective(result.x);
    }
    return status;
  }

  DenseQpSolver<N, NEq, NIneq> solver_;
  ProblemType subproblem_;
  ResultType step_;
  Eigen::Matrix<double, N, 1> centre_;
  int proximal_steps_ = 0;
  double rho_ = 0.0;
};

}  // namespace ergolift::qp
