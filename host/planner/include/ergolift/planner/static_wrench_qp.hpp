#pragma once
// The static wrench distribution at a fixed posture: the contact wrenches that hold both
// agents and the box in static equilibrium, inside their cones and the joints' effort limits,
// with the least weighted static joint torques. At a fixed posture the torques are affine in
// the wrenches, so this is a strictly convex QP (with a small Tikhonov term), solved with the
// project's dense QP solver and warm-started from its previous active set.
//
// The posture planner's reduced problem runs over the postures alone and takes its cost and
// gradient from this QP: by the envelope theorem the gradient of the optimal value in the
// posture is that of the Lagrangian, ∂f/∂y + (∂c_eq/∂y)ᵀ y_eq + (∂c_in/∂y)ᵀ y_in, with the
// QP's multipliers (qp/kkt.hpp: they multiply the rows as written below).
//
// The caller gives everything linearised at a wrench w0 (exact: all of it is affine or
// quadratic in w):
//   f(w)    = f(w0) + g0ᵀ (w - w0) + ½ (w - w0)ᵀ H (w - w0)
//   c_eq(w) = c_eq(w0) + A_eq (w - w0) = 0,    c_in(w) = c_in(w0) + A_in (w - w0) <= 0,
//   w_k = 0 for the fixed variables k (a point hold's moments).
//
// At a posture whose agents no wrench can hold (a centre of mass beyond the feet) the QP is
// infeasible. (An elastic equilibrium, c_eq + s = 0 with ½ rho |s|² in the cost, was tried:
// from a nominal start the penalty's slopes were so steep that SLSQP stalled.)
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "ergolift/qp/dense_qp_solver.hpp"

namespace ergolift::planner {

class StaticWrenchQp {
 public:
  static constexpr int Dyn = Eigen::Dynamic;
  using Solver = qp::DenseQpSolver<Dyn, Dyn, Dyn>;
  using Problem = qp::Problem<Dyn, Dyn, Dyn>;
  using Result = qp::Result<Dyn, Dyn, Dyn>;

  // Relative Tikhonov weight on the wrenches: some wrench directions load no joint (H is
  // only semi-definite), and the solver needs a strictly convex problem.
  double regularization = 1e-9;

  void resize(int n_wrenches, int n_equalities, const std::vector<int>& fixed, int n_rows) {
    n_eq_ = n_equalities;
    const int n = n_wrenches;
    const int m_eq = n_equalities + static_cast<int>(fixed.size());
    problem_.resize(n, m_eq, n_rows);
    result_.resize(n, m_eq, n_rows);
    solver_.resize(n, m_eq, n_rows);
    problem_.H.setZero();
    problem_.g.setZero();
    problem_.A_eq.setZero();
    problem_.b_eq.setZero();
    problem_.A.setZero();
    problem_.l.setConstant(-std::numeric_limits<double>::infinity());
    problem_.lx.setConstant(-std::numeric_limits<double>::infinity());
    problem_.ux.setConstant(std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < fixed.size(); ++k) problem_.A_eq(n_equalities + k, fixed[k]) = 1.0;
    warm_ = false;
  }

  // The next solve starts cold (a new height, a new start).
  void forget_warm_start() { warm_ = false; }

  template <class MH, class VG, class MEq, class VEq, class MIn, class VIn, class VW>
  qp::QpStatus solve(const MH& H, const VG& g0, const MEq& A_eq, const VEq& c_eq0,
                     const MIn& A_in, const VIn& c_in0, const VW& w0) {
    const double eps = regularization * std::max(1.0, H.diagonal().maxCoeff());
    problem_.H = H;
    problem_.H.diagonal().array() += eps;
    problem_.g = g0 - H * w0;
    problem_.A_eq.topRows(n_eq_) = A_eq;
    problem_.b_eq.head(n_eq_) = A_eq * w0 - c_eq0;
    problem_.A = A_in;
    problem_.u = A_in * w0 - c_in0;
    const qp::QpStatus s = warm_ ? solver_.solve(problem_, result_.active_set, result_)
                                 : solver_.solve(problem_, result_);
    warm_ = s == qp::QpStatus::optimal;
    regularization_value_ = 0.5 * eps * w().squaredNorm();
    return s;
  }

  const Eigen::VectorXd& w() const { return result_.x; }
  // Multipliers of c_eq and c_in.
  auto y_eq() const { return result_.y_eq.head(n_eq_); }
  const Eigen::VectorXd& y_in() const { return result_.y; }
  // ½ eps |w|²: the Tikhonov term's share of the optimal value.
  double regularization_value() const { return regularization_value_; }

 private:
  Solver solver_;
  Problem problem_;
  Result result_;
  int n_eq_ = 0;
  bool warm_ = false;
  double regularization_value_ = 0.0;
};

}  // namespace ergolift::planner
