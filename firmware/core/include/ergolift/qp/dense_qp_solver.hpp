#pragma once
// Dense, strictly convex QP solver with compile-time sizes and no heap: the dual active-set
// method of Goldfarb and Idnani (Math. Programming 27, 1983), with the factorisation updated
// by Givens rotations as constraints enter and leave the working set.
//
// Problem (problem.hpp):  minimise ½xᵀHx + gᵀx  s.t.  A_eq x = b_eq,  l ≤ Ax ≤ u,  lx ≤ x ≤ ux.
//
// Requirements: H symmetric positive definite (checked: a failed Cholesky factorisation or
// an asymmetric H gives invalid_input). All data finite except bounds, which may be ±∞.
//
// Method. Write every active side as nᵀx ≥ b (a lower side has n = a, b = l; an upper side
// n = −a, b = −u). With H = LLᵀ the solver keeps J = L⁻ᵀQ and an upper-triangular R such
// that Jᵀ C_Wᵀ = [R; 0] for the normals C_W of the working set W, so that
//   x(W) = J₁ R⁻ᵀ b_W − J₂ J₂ᵀ g   and   u(W) = R⁻¹ (R⁻ᵀ b_W + J₁ᵀ g)
// are the minimiser on W (as equalities) and its multipliers (Hx + g = C_Wᵀ u).
//  1. Factorise H, set J = L⁻ᵀ, add the equalities to the factorisation (a dependent
//     equality is skipped and its consistency checked afterwards).
//  2. Warm start: also add the sides of the given active set (dependent ones are skipped),
//     compute x(W), u(W) directly and remove inequality sides with negative multipliers
//     until u ≥ 0. This is a valid dual-feasible start, whatever H and A did since the
//     active set was found. A cold start is the same with an empty active set.
//  3. Goldfarb–Idnani: take the most violated side (distance scaled by ‖n‖), step along
//     the primal direction z = J₂J₂ᵀn and the dual direction r = R⁻¹J₁ᵀn, removing sides
//     whose multiplier reaches zero, until the side is active. Repeat until no side is
//     violated. No primal direction and no blocking multiplier means infeasible: reported
//     at once, not by running to the cap.
//  4. Recompute x and the multipliers from the final factorisation, compute the KKT
//     residuals, and report optimal only if they are within Settings::certificate_tolerance.
// Result::iterations counts active-set changes in steps 2 and 3 (forming the initial working
// set in step 1 is not counted), capped by Settings::max_iterations.
//
// Why this method (measured, see host/qp/README.md): at the controller's size (48 variables,
// 32 equalities, ~13 active inequalities) the equalities fix most of the working set; the
// dual method needs no feasible starting point, its warm start is valid even after H and A
// changed, and each change of the working set costs O(N²) with no refactorisation.
//
// Memory: every array is a member (fixed size unless a size is Eigen::Dynamic, which is for
// host tools; then construct with the sizes). solve() never allocates for fixed sizes.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "ergolift/qp/active_set.hpp"
#include "ergolift/qp/kkt.hpp"
#include "ergolift/qp/problem.hpp"
#include "ergolift/qp/result.hpp"
#include "ergolift/qp/settings.hpp"
#include "ergolift/qp/status.hpp"

namespace ergolift::qp {

namespace detail {
constexpr int add_sizes(int a, int b) noexcept {
  return (a == Eigen::Dynamic || b == Eigen::Dynamic) ? Eigen::Dynamic : a + b;
}
}  // namespace detail

template <int N, int NEq, int NIneq>
class DenseQpSolver {
  static_assert(N == Eigen::Dynamic || N > 0, "a QP needs at least one variable");

 public:
  using ProblemType = Problem<N, NEq, NIneq>;
  using ResultType = Result<N, NEq, NIneq>;
  using ActiveSetType = ActiveSet<N, NIneq>;
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  // Fixed sizes: ready to use. Dynamic sizes: use the sizing constructor.
  DenseQpSolver() noexcept { resize(N < 0 ? 0 : N, NEq < 0 ? 0 : NEq, NIneq < 0 ? 0 : NIneq); }
  DenseQpSolver(int n, int n_eq, int n_ineq) { resize(n, n_eq, n_ineq); }

  // Setup only (allocates when a size is dynamic).
  void resize(int n, int n_eq, int n_ineq) {
    n_ = n;
    n_eq_ = n_eq;
    n_ineq_ = n_ineq;
    llt_ = Eigen::LLT<Matrix>(n);
    J_.setZero(n, n);
    R_.setZero(n, n);
    x_.setZero(n);
    d_.setZero(n);
    z_.setZero(n);
    r_.setZero(n);
    u_.setZero(n);
    b_active_.setZero(n);
    work_.setZero(n);
    work2_.setZero(n);
    normal_.setZero(n);
    active_code_.setZero(n);
    active_sigma_.setZero(n);
    ax_.setZero(n_ineq);
    row_norm_.setZero(n_ineq);
    state_.setZero(n_ineq + n);
    eq_skipped_.setZero(n_eq);
  }

  Settings& settings() noexcept { return settings_; }
  [[nodiscard]] const Settings& settings() const noexcept { return settings_; }

  // Cold solve.
  QpStatus solve(const ProblemType& p, ResultType& result) noexcept {
    return run(p, nullptr, result);
  }
  // Warm-started solve: `initial` is typically the previous tick's result.active_set
  // (it may alias result.active_set).
  QpStatus solve(const ProblemType& p, const ActiveSetType& initial, ResultType& result) noexcept {
    return run(p, &initial, result);
  }

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  // ---- constraint access. Codes: equality j → j (sigma 0); row i of A → i, bound on
  // variable k → n_ineq + k (sigma +1 lower side, −1 upper side). Side: nᵀx ≥ b.
  void load_normal(const ProblemType& p, int code, int sigma) noexcept {
    if (sigma == 0) {
      normal_ = p.A_eq.row(code).transpose();
    } else if (code < n_ineq_) {
      normal_ = static_cast<double>(sigma) * p.A.row(code).transpose();
    } else {
      normal_.setZero();
      normal_(code - n_ineq_) = static_cast<double>(sigma);
    }
  }
  [[nodiscard]] double side_rhs(const ProblemType& p, int code, int sigma) const noexcept {
    if (sigma == 0) return p.b_eq(code);
    if (code < n_ineq_) return sigma > 0 ? p.l(code) : -p.u(code);
    return sigma > 0 ? p.lx(code - n_ineq_) : -p.ux(code - n_ineq_);
  }
  // nᵀx for the side.
  [[nodiscard]] double side_value(const ProblemType& p, int code, int sigma) const noexcept {
    if (sigma == 0) return p.A_eq.row(code).dot(x_);
    if (code < n_ineq_) return static_cast<double>(sigma) * p.A.row(code).dot(x_);
    return static_cast<double>(sigma) * x_(code - n_ineq_);
  }
  // d = Jᵀn for the side.
  void compute_d(const ProblemType& p, int code, int sigma) noexcept {
    if (sigma != 0 && code >= n_ineq_) {
      d_ = static_cast<double>(sigma) * J_.row(code - n_ineq_).transpose();
    } else {
      load_normal(p, code, sigma);
      d_.noalias() = J_.transpose() * normal_;
    }
  }

  // ---- factorisation updates
  // Rotates columns a and b of J: (a, b) ← (c·a + s·b, −s·a + c·b).
  void rotate_columns(int a, int b, double c, double s) noexcept {
    double* ja = J_.col(a).data();
    double* jb = J_.col(b).data();
    const int rows = N > 0 ? N : n_;  // a compile-time trip count for fixed sizes
    for (int i = 0; i < rows; ++i) {
      const double va = ja[i];
      const double vb = jb[i];
      ja[i] = c * va + s * vb;
      jb[i] = c * vb - s * va;
    }
  }

  // Adds the side whose d = Jᵀn is in d_. Returns false (and changes nothing) if it is
  // linearly dependent on the working set.
  bool add_to_factorization(int code, int sigma, double multiplier) noexcept {
    const int q = q_;
    const double whole = d_.norm();
    const double outside = d_.tail(n_ - q).norm();
    if (!(outside > settings_.dependence_tolerance * whole) || q >= n_) return false;
    for (int j = n_ - 1; j > q; --j) {
      const double a = d_(j - 1);
      const double b = d_(j);
      if (b == 0.0) continue;
      const double h = std::sqrt(a * a + b * b);
      const double c = a / h;
      const double s = b / h;
      d_(j - 1) = h;
      d_(j) = 0.0;
      rotate_columns(j - 1, j, c, s);
    }
    R_.col(q).head(q + 1) = d_.head(q + 1);
    active_code_(q) = code;
    active_sigma_(q) = sigma;
    u_(q) = multiplier;
    if (sigma != 0) state_(code) = static_cast<std::int8_t>(sigma);
    ++q_;
    return true;
  }

  // Removes the working-set entry at position k (an inequality side).
  void drop_from_factorization(int k) noexcept {
    const int q = q_;
    state_(active_code_(k)) = 0;
    for (int j = k; j < q - 1; ++j) {
      active_code_(j) = active_code_(j + 1);
      active_sigma_(j) = active_sigma_(j + 1);
      u_(j) = u_(j + 1);
      R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    }
    // R (q × q−1) is now upper Hessenberg from column k: restore triangularity.
    for (int j = k; j < q - 1; ++j) {
      const double a = R_(j, j);
      const double b = R_(j + 1, j);
      if (b != 0.0) {
        const double h = std::sqrt(a * a + b * b);
        const double c = a / h;
        const double s = b / h;
        R_(j, j) = h;
        R_(j + 1, j) = 0.0;
        for (int col = j + 1; col < q - 1; ++col) {
          const double ra = R_(j, col);
          const double rb = R_(j + 1, col);
          R_(j, col) = c * ra + s * rb;
          R_(j + 1, col) = c * rb - s * ra;
        }
        rotate_columns(j, j + 1, c, s);
      }
    }
    R_.col(q - 1).setZero();
    --q_;
  }

  // r = R⁻¹ d.head(q) (back substitution, column oriented).
  void solve_r(int q) noexcept {
    work_.head(q) = d_.head(q);
    for (int j = q - 1; j >= 0; --j) {
      const double rj = work_(j) / R_(j, j);
      r_(j) = rj;
      work_.head(j) -= rj * R_.col(j).head(j);
    }
  }

  // x and u from the factorisation of the working set (formulas in the header comment).
  void solve_on_working_set(const ProblemType& p) noexcept {
    const int q = q_;
    for (int k = 0; k < q; ++k) {
      b_active_(k) = side_rhs(p, active_code_(k), active_sigma_(k));
    }
    // work_ = R⁻ᵀ b_W (forward substitution, Rᵀ is lower triangular)
    for (int j = 0; j < q; ++j) {
      work_(j) = (b_active_(j) - R_.col(j).head(j).dot(work_.head(j))) / R_(j, j);
    }
    work2_.head(q).noalias() = J_.leftCols(q).transpose() * p.g;
    d_.head(q) = work_.head(q) + work2_.head(q);
    x_.noalias() = J_.leftCols(q) * work_.head(q);
    work2_.tail(n_ - q).noalias() = J_.rightCols(n_ - q).transpose() * p.g;
    x_.noalias() -= J_.rightCols(n_ - q) * work2_.tail(n_ - q);
    solve_r(q);
    u_.head(q) = r_.head(q);
  }

  // ---- validation
  [[nodiscard]] bool valid_bounds(double lo, double hi) const noexcept {
    return !std::isnan(lo) && !std::isnan(hi) && lo <= hi && lo != kInfinity && hi != -kInfinity;
  }
  [[nodiscard]] bool valid(const ProblemType& p) const noexcept {
    if (p.H.rows() != n_ || p.H.cols() != n_ || p.g.size() != n_ || p.A_eq.rows() != n_eq_ ||
        p.A_eq.cols() != n_ || p.b_eq.size() != n_eq_ || p.A.rows() != n_ineq_ ||
        p.A.cols() != n_ || p.l.size() != n_ineq_ || p.u.size() != n_ineq_ ||
        p.lx.size() != n_ || p.ux.size() != n_) {
      return false;
    }
    if (!p.H.allFinite() || !p.g.allFinite() || !p.A_eq.allFinite() || !p.b_eq.allFinite() ||
        !p.A.allFinite()) {
      return false;
    }
    for (int i = 0; i < n_ineq_; ++i) {
      if (!valid_bounds(p.l(i), p.u(i))) return false;
    }
    for (int i = 0; i < n_; ++i) {
      if (!valid_bounds(p.lx(i), p.ux(i))) return false;
    }
    const double scale = std::max(1.0, p.H.cwiseAbs().maxCoeff());
    for (int j = 0; j < n_; ++j) {
      for (int i = j + 1; i < n_; ++i) {
        if (std::abs(p.H(i, j) - p.H(j, i)) > 1e-12 * scale) return false;
      }
    }
    return true;
  }

  // ---- the method
  QpStatus finish(const ProblemType& p, ResultType& result, QpStatus status) noexcept {
    result.status = status;
    if (status == QpStatus::invalid_input) {
      result.kkt = KktResiduals{};
      result.objective = std::numeric_limits<double>::quiet_NaN();
      return status;
    }
    result.x = x_;
    result.y_eq.setZero();
    result.y.setZero();
    result.y_x.setZero();
    result.active_set.clear();
    for (int k = 0; k < q_; ++k) {
      const int code = active_code_(k);
      const int sigma = active_sigma_(k);
      // GI: Hx + g = Σ u n with n = σa, so y = −σ u in the convention of kkt.hpp.
      if (sigma == 0) {
        result.y_eq(code) = -u_(k);
      } else if (code < n_ineq_) {
        result.y(code) = -sigma * u_(k);
        result.active_set.rows(code) = sigma > 0 ? active_side::lower : active_side::upper;
      } else {
        result.y_x(code - n_ineq_) = -sigma * u_(k);
        result.active_set.bounds(code - n_ineq_) =
            sigma > 0 ? active_side::lower : active_side::upper;
      }
    }
    result.objective = p.objective(x_);
    result.kkt = compute_kkt_residuals(p, result.x, result.y_eq, result.y, result.y_x);
    if (status == QpStatus::optimal && !(result.kkt.max() <= settings_.certificate_tolerance)) {
      result.status = QpStatus::numerical_failure;
    }
    return result.status;
  }

  [[nodiscard]] bool violated(double rhs, double value) const noexcept {
    return rhs - value > settings_.primal_tolerance * std::max(1.0, std::abs(rhs));
  }

  // Picks the most violated inactive side. Returns false if none.
  bool most_violated(const ProblemType& p, int& code, int& sigma) noexcept {
    ax_.noalias() = p.A * x_;
    double worst = 0.0;
    code = -1;
    for (int i = 0; i < n_ineq_; ++i) {
      if (state_(i) != 0) continue;
      const double scale = 1.0 / std::max(row_norm_(i), 1e-300);
      if (violated(p.l(i), ax_(i)) && (p.l(i) - ax_(i)) * scale > worst) {
        worst = (p.l(i) - ax_(i)) * scale;
        code = i;
        sigma = 1;
      }
      if (violated(-p.u(i), -ax_(i)) && (ax_(i) - p.u(i)) * scale > worst) {
        worst = (ax_(i) - p.u(i)) * scale;
        code = i;
        sigma = -1;
      }
    }
    for (int k = 0; k < n_; ++k) {
      if (state_(n_ineq_ + k) != 0) continue;
      if (violated(p.lx(k), x_(k)) && p.lx(k) - x_(k) > worst) {
        worst = p.lx(k) - x_(k);
        code = n_ineq_ + k;
        sigma = 1;
      }
      if (violated(-p.ux(k), -x_(k)) && x_(k) - p.ux(k) > worst) {
        worst = x_(k) - p.ux(k);
        code = n_ineq_ + k;
        sigma = -1;
      }
    }
    return code >= 0;
  }

  [[nodiscard]] bool side_exists(const ProblemType& p, int code, int sigma) const noexcept {
    const double b = side_rhs(p, code, sigma);
    return !std::isinf(b);
  }

  QpStatus run(const ProblemType& p, const ActiveSetType* initial, ResultType& result) noexcept {
    result.iterations = 0;
    q_ = 0;
    state_.setZero();
    if (!valid(p)) return finish(p, result, QpStatus::invalid_input);
    llt_.compute(p.H);
    if (llt_.info() != Eigen::Success) return finish(p, result, QpStatus::invalid_input);

    // J = L⁻ᵀ (upper triangular).
    J_.setIdentity();
    llt_.matrixL().transpose().solveInPlace(J_);  // Lᵀ J = I
    row_norm_ = p.A.rowwise().norm();

    // Step 1: equalities.
    for (int j = 0; j < n_eq_; ++j) {
      compute_d(p, j, 0);
      eq_skipped_(j) = add_to_factorization(j, 0, 0.0) ? 0 : 1;
    }
    q_eq_ = q_;

    // Step 2: warm start.
    if (initial != nullptr && initial->rows.size() == n_ineq_ && initial->bounds.size() == n_) {
      for (int code = 0; code < n_ineq_ + n_; ++code) {
        const std::int8_t side =
            code < n_ineq_ ? initial->rows(code) : initial->bounds(code - n_ineq_);
        if (side == active_side::inactive || q_ >= n_) continue;
        const int sigma = side == active_side::lower ? 1 : -1;
        if (!side_exists(p, code, sigma)) continue;
        compute_d(p, code, sigma);
        add_to_factorization(code, sigma, 0.0);
      }
    }
    solve_on_working_set(p);
    for (int j = 0; j < n_eq_; ++j) {
      if (eq_skipped_(j) == 0) continue;
      const double residual = std::abs(p.A_eq.row(j).dot(x_) - p.b_eq(j));
      const double scale = std::max({1.0, std::abs(p.b_eq(j)), row_norm_eq(p, j) * x_.norm()});
      if (residual > 1e3 * settings_.primal_tolerance * scale) {
        return finish(p, result, QpStatus::infeasible);
      }
    }
    while (true) {
      int worst = -1;
      double most_negative = 0.0;
      for (int k = q_eq_; k < q_; ++k) {
        if (u_(k) < most_negative) {
          most_negative = u_(k);
          worst = k;
        }
      }
      if (worst < 0) break;
      if (result.iterations >= settings_.max_iterations) {
        return finish(p, result, QpStatus::iteration_limit);
      }
      drop_from_factorization(worst);
      ++result.iterations;
      solve_on_working_set(p);
    }
    if (!x_.allFinite()) return finish(p, result, QpStatus::numerical_failure);

    // Step 3: Goldfarb–Idnani iterations.
    int code = -1;
    int sigma = 0;
    while (most_violated(p, code, sigma)) {
      double multiplier = 0.0;  // of the entering side
      while (true) {
        if (result.iterations >= settings_.max_iterations) {
          return finish(p, result, QpStatus::iteration_limit);
        }
        compute_d(p, code, sigma);
        const int q = q_;
        const double whole = d_.norm();
        const double outside2 = q < n_ ? d_.tail(n_ - q).squaredNorm() : 0.0;
        const double tol = settings_.dependence_tolerance * whole;
        const bool primal_step = outside2 > tol * tol && whole > 0.0;
        if (primal_step) z_.noalias() = J_.rightCols(n_ - q) * d_.tail(n_ - q);
        solve_r(q);
        // Dual step length: the first inequality multiplier to reach zero.
        double t1 = kInfinity;
        int blocking = -1;
        for (int k = q_eq_; k < q; ++k) {
          if (r_(k) > 0.0) {
            const double ratio = u_(k) / r_(k);
            if (ratio < t1) {
              t1 = ratio;
              blocking = k;
            }
          }
        }
        const double slack = side_value(p, code, sigma) - side_rhs(p, code, sigma);
        const double t2 = primal_step ? std::max(0.0, -slack / outside2) : kInfinity;
        if (!primal_step && blocking < 0) return finish(p, result, QpStatus::infeasible);
        const double t = std::min(t1, t2);
        if (!std::isfinite(t)) return finish(p, result, QpStatus::numerical_failure);
        if (primal_step) x_ += t * z_;
        u_.head(q) -= t * r_.head(q);
        multiplier += t;
        ++result.iterations;
        if (primal_step && t2 <= t1) {
          // d_ still holds Jᵀn: J has not changed since compute_d.
          if (!add_to_factorization(code, sigma, multiplier)) {
            return finish(p, result, QpStatus::numerical_failure);
          }
          break;
        }
        u_(blocking) = 0.0;
        drop_from_factorization(blocking);
      }
    }

    // Step 4: polish from the factorisation and certify.
    solve_on_working_set(p);
    for (int k = q_eq_; k < q_; ++k) u_(k) = std::max(u_(k), 0.0);
    if (!x_.allFinite()) return finish(p, result, QpStatus::numerical_failure);
    return finish(p, result, QpStatus::optimal);
  }

  [[nodiscard]] double row_norm_eq(const ProblemType& p, int j) const noexcept {
    return p.A_eq.row(j).norm();
  }

  Settings settings_{};
  int n_ = 0;
  int n_eq_ = 0;
  int n_ineq_ = 0;
  int q_ = 0;     // size of the working set
  int q_eq_ = 0;  // equalities in it (they come first)

  Eigen::LLT<Matrix> llt_;
  Matrix J_;
  Matrix R_;
  Vector x_;
  Vector d_;
  Vector z_;
  Vector r_;
  Vector u_;  // multipliers of the working set (GI sign: Hx + g = Σ u n)
  Vector b_active_;
  Vector work_;
  Vector work2_;
  Vector normal_;
  Eigen::Matrix<int, N, 1> active_code_;
  Eigen::Matrix<int, N, 1> active_sigma_;
  Eigen::Matrix<double, NIneq, 1> ax_;
  Eigen::Matrix<double, NIneq, 1> row_norm_;
  Eigen::Matrix<std::int8_t, detail::add_sizes(NIneq, N), 1> state_;  // side active per code
  Eigen::Matrix<std::int8_t, NEq, 1> eq_skipped_;
};

}  // namespace ergolift::qp
