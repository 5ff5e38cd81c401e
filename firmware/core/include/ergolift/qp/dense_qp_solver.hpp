#pragma once
// Dense, strictly convex QP solver with compile-time sizes and no heap: the dual active-set
// method of Goldfarb and Idnani (Math. Programming 27, 1983), with the factorisation updated
// by Givens rotations as constraints enter and leave the working set.
//
// Problem (problem.hpp):  minimise ½xᵀHx + gᵀx  s.t.  A_eq x = b_eq,  l ≤ Ax ≤ u,  lx ≤ x ≤ ux.
//
// Requirements: H symmetric (checked, to 1e-12 of its largest diagonal entry) and positive
// definite on the null space of A_eq (in particular: H positive definite). A failed Cholesky
// factorisation of the reduced Hessian gives invalid_input. All data finite except bounds,
// which may be ±∞.
//
// Method.
//  1. Eliminate the equalities (equality_elimination.hpp): x = x_p + Z w with Z a basis of
//     the null space of A_eq; dependent equalities are detected by the rank test and must be
//     consistent (else: infeasible). The reduced problem in w has the Hessian ZᵀHZ = LLᵀ and
//     the gradient Zᵀ(H x_p + g); every inequality side nᵀx ≥ b becomes (Zᵀn)ᵀw ≥ b − nᵀx_p
//     (a lower side has n = a, b = l; an upper side n = −a, b = −u).
//  2. Goldfarb–Idnani on the reduced problem. The solver keeps J = L⁻ᵀQ and an upper
//     triangular R with Jᵀ C_Wᵀ = [R; 0] for the (reduced) normals C_W of the working set W,
//     so that the minimiser on W (as equalities) and its multipliers (Hw + g = C_Wᵀ u) are
//        w(W) = J₁ R⁻ᵀ b_W − J₂ J₂ᵀ g,   u(W) = R⁻¹ (R⁻ᵀ b_W + J₁ᵀ g).
//     A side enters W by one Householder reflection of J₂; one leaves by Givens rotations
//     that restore R to triangular form. Both cost O(m²) in the reduced dimension m.
//  3. Warm start: the sides of the given active set enter the factorisation first
//     (dependent ones are skipped), then w(W), u(W) are computed directly and sides with
//     negative multipliers leave until u ≥ 0. This is a valid dual-feasible start whatever
//     H and A did since the active set was found. A cold start is an empty active set.
//     If more than Settings::warm_start_drop_limit sides would have to leave, the optimum
//     has moved to another vertex: the working set is emptied instead, and in step 4 the
//     given sides enter first (the most violated of them each time) before any other.
//  4. Iterations: take the most violated side (distance scaled by ‖a‖), step along the
//     primal direction z = J₂J₂ᵀn and the dual direction r = R⁻¹J₁ᵀn, removing sides whose
//     multiplier reaches zero, until the side is active. Repeat until no side is violated.
//     No primal direction and no blocking multiplier means infeasible: reported at once,
//     not by running to the cap.
//  5. Recompute w and u from the final factorisation (unless step 4 took no step: then they
//     come from it already), recover the equality multipliers
//     from A_eqᵀ y_eq = −(Hx + g + Aᵀy + y_x), compute the KKT residuals of the original
//     problem and report optimal only if they are within Settings::certificate_tolerance.
// Result::iterations counts active-set changes in steps 3 and 4 (the sides entering in the
// warm start are not counted), capped by Settings::max_iterations.
//
// Why this method (measured, see host/qp/README.md): at the controller's size (48 variables,
// 32 equalities, ~13–16 active inequalities) the equalities leave a small reduced problem;
// the dual method needs no feasible starting point, its warm start stays valid after H and A
// changed, and each change of the working set costs O(m²) with no refactorisation.
//
// Memory: every array is a member, fixed size (or fixed maximum size) unless a size is
// Eigen::Dynamic, which is for host tools; then construct with the sizes. solve() never
// allocates for fixed sizes (proved by tests/unit/qp with a counting allocator).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "ergolift/qp/active_set.hpp"
#include "ergolift/qp/equality_elimination.hpp"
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
// True if every entry is finite (Inf · 0 and NaN · 0 are NaN).
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  return m.size() == 0 || (m.array() * 0.0).sum() == 0.0;
}
}  // namespace detail

template <int N, int NEq, int NIneq>
class DenseQpSolver {
  static_assert(N == Eigen::Dynamic || N > 0, "a QP needs at least one variable");

 public:
  using ProblemType = Problem<N, NEq, NIneq>;
  using ResultType = Result<N, NEq, NIneq>;
  using ActiveSetType = ActiveSet<N, NIneq>;

  // Fixed sizes: ready to use. Dynamic sizes: use the sizing constructor.
  DenseQpSolver() noexcept { resize(N < 0 ? 0 : N, NEq < 0 ? 0 : NEq, NIneq < 0 ? 0 : NIneq); }
  DenseQpSolver(int n, int n_eq, int n_ineq) { resize(n, n_eq, n_ineq); }

  // Setup only (allocates when a size is dynamic).
  void resize(int n, int n_eq, int n_ineq) {
    n_ = n;
    n_eq_ = n_eq;
    n_ineq_ = n_ineq;
    elimination_.resize(n, n_eq);
    HZ_.setZero(n, n);
    H_basic_.setZero(n, n);
    X_basic_.setZero(n, n);
    HZ_basic_.setZero(n, n);
    H_reduced_.setZero(n, n);
    J_.setZero(n, n);
    J_rows_.setZero(n, n);
    R_.setZero(n, n);
    for (Vector* v : {&x_, &w_, &g_reduced_, &d_, &z_, &r_, &u_, &b_active_, &work_, &work2_,
                      &normal_, &row_}) {
      v->setZero(n);
    }
    active_code_.setZero(n);
    active_sigma_.setZero(n);
    ax_.setZero(n_ineq);
    inverse_row_norm_.setZero(n_ineq);
    state_.setZero(n_ineq + n);
    prior_code_.setZero(n_ineq + n);
    prior_sigma_.setZero(n_ineq + n);
    kkt_products_.hx.setZero(n);
    kkt_products_.aeq_t_y.setZero(n);
    kkt_products_.a_t_y.setZero(n);
    kkt_products_.aeq_x.setZero(n_eq);
    kkt_products_.a_x.setZero(n_ineq);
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
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  // Reduced-space matrices: run-time size m ≤ N, storage inside the object.
  using ReducedMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, N, N>;
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  // ---- constraint access. Codes: row i of A → i, bound on variable k → n_ineq + k;
  // sigma +1 lower side, −1 upper side. Side: nᵀx ≥ b.
  [[nodiscard]] double side_rhs(const ProblemType& p, int code, int sigma) const noexcept {
    if (code < n_ineq_) return sigma > 0 ? p.l(code) : -p.u(code);
    return sigma > 0 ? p.lx(code - n_ineq_) : -p.ux(code - n_ineq_);
  }
  // nᵀv for the side, v in the original space.
  template <typename V>
  [[nodiscard]] double side_dot(const ProblemType& p, int code, int sigma, const V& v) const noexcept {
    if (code < n_ineq_) return static_cast<double>(sigma) * p.A.row(code).dot(v);
    return static_cast<double>(sigma) * v(code - n_ineq_);
  }
  // Right-hand side of the side in the reduced space: b − nᵀx_p.
  [[nodiscard]] double reduced_rhs(const ProblemType& p, int code, int sigma) const noexcept {
    return side_rhs(p, code, sigma) - side_dot(p, code, sigma, elimination_.particular_solution());
  }
  // d = Jᵀ Zᵀ n for the side. Products of this form (Mᵀv, dot products along the columns of a
  // small run-time-sized block) are evaluated coefficient by coefficient (lazyProduct):
  // Eigen's matrix-vector kernel spends more on its set-up than on the ≤ 48 × 48 product
  // (on bench_qp, 1 µs of a 20 µs warm solve).
  void compute_d(const ProblemType& p, int code, int sigma) noexcept {
    const int m = m_;
    const auto& Z = elimination_.null_space();
    if (code < n_ineq_) {
      // Only the row's span of non-zeros meets Z (the controller's cone rows have 6 of 48).
      row_ = static_cast<double>(sigma) * p.A.row(code).transpose();
      int first = 0;
      int last = n_ - 1;
      while (first < last && row_(first) == 0.0) ++first;
      while (last > first && row_(last) == 0.0) --last;
      const int span = last - first + 1;
      normal_.head(m) =
          Z.middleRows(first, span).transpose().lazyProduct(row_.segment(first, span));
    } else {
      normal_.head(m) = static_cast<double>(sigma) * Z.row(code - n_ineq_).transpose();
    }
    d_.head(m) = J_.topLeftCorner(m, m).transpose().lazyProduct(normal_.head(m));
  }

  // ---- factorisation updates
  // Rotates columns a and b of J: (a, b) ← (c·a + s·b, −s·a + c·b).
  void rotate_columns(int a, int b, double c, double s) noexcept {
    double* ja = J_.col(a).data();
    double* jb = J_.col(b).data();
    for (int i = 0; i < m_; ++i) {
      const double va = ja[i];
      const double vb = jb[i];
      ja[i] = c * va + s * vb;
      jb[i] = c * vb - s * va;
    }
  }

  // Adds the side whose d = JᵀZᵀn is in d_. Returns false (and changes nothing) if it is
  // linearly dependent on the working set.
  bool add_to_factorization(int code, int sigma, double multiplier) noexcept {
    const int q = q_;
    const int m = m_;
    if (q >= m) return false;
    const double whole = d_.head(m).norm();
    const double outside = d_.segment(q, m - q).norm();
    if (!(outside > settings_.dependence_tolerance * whole)) return false;
    if (m - q > 1) {
      // Householder reflection P = I − β v vᵀ on columns q..m−1 with P d₂ = α e₁.
      const double dq = d_(q);
      const double alpha = dq >= 0.0 ? -outside : outside;
      const int k = m - q;
      work_.head(k) = d_.segment(q, k);
      work_(0) -= alpha;
      const double beta = 1.0 / (alpha * (alpha - dq));
      auto J2 = J_.block(0, q, m, k);
      work2_.head(m).noalias() = J2 * work_.head(k);
      work2_.head(m) *= beta;
      J2.noalias() -= work2_.head(m) * work_.head(k).transpose();
      d_(q) = alpha;
    }
    R_.col(q).head(q + 1) = d_.head(q + 1);
    active_code_(q) = code;
    active_sigma_(q) = sigma;
    u_(q) = multiplier;
    state_(code) = static_cast<std::int8_t>(sigma);
    ++q_;
    return true;
  }

  // Removes the working-set entry at position k.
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
    R_.col(q - 1).head(q).setZero();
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

  void update_x() noexcept {
    ax_current_ = false;
    x_ = elimination_.particular_solution();
    x_.noalias() += elimination_.null_space() * w_.head(m_);
  }

  // w, x and u from the factorisation of the working set (formulas in the header comment).
  void solve_on_working_set(const ProblemType& p) noexcept {
    const int q = q_;
    const int m = m_;
    for (int k = 0; k < q; ++k) {
      b_active_(k) = reduced_rhs(p, active_code_(k), active_sigma_(k));
    }
    // work_ = R⁻ᵀ b_W (forward substitution, Rᵀ is lower triangular)
    for (int j = 0; j < q; ++j) {
      work_(j) = (b_active_(j) - R_.col(j).head(j).dot(work_.head(j))) / R_(j, j);
    }
    work2_.head(m) = J_.topLeftCorner(m, m).transpose().lazyProduct(g_reduced_.head(m));
    d_.head(q) = work_.head(q) + work2_.head(q);
    w_.head(m).noalias() = J_.topLeftCorner(m, q) * work_.head(q);
    w_.head(m).noalias() -= J_.block(0, q, m, m - q) * work2_.segment(q, m - q);
    solve_r(q);
    u_.head(q) = r_.head(q);
    update_x();
  }

  // ---- validation
  // lo ≤ hi, lo ≠ +∞, hi ≠ −∞, neither NaN (a NaN fails every comparison).
  template <typename V>
  [[nodiscard]] static bool valid_bounds(const V& lo, const V& hi) noexcept {
    return lo.size() == 0 || (lo.array() <= hi.array() && lo.array() < kInfinity &&
                              hi.array() > -kInfinity)
                                 .all();
  }
  [[nodiscard]] bool valid(const ProblemType& p) noexcept {
    if (p.H.rows() != n_ || p.H.cols() != n_ || p.g.size() != n_ || p.A_eq.rows() != n_eq_ ||
        p.A_eq.cols() != n_ || p.b_eq.size() != n_eq_ || p.A.rows() != n_ineq_ ||
        p.A.cols() != n_ || p.l.size() != n_ineq_ || p.u.size() != n_ineq_ ||
        p.lx.size() != n_ || p.ux.size() != n_) {
      return false;
    }
    using detail::all_finite;
    if (!all_finite(p.A) || !all_finite(p.g) || !all_finite(p.A_eq) || !all_finite(p.b_eq)) {
      return false;
    }
    return valid_bounds(p.l, p.u) && valid_bounds(p.lx, p.ux) && valid_hessian(p.H);
  }
  // H finite and symmetric to 1e-12 of its largest diagonal entry (which bounds every entry
  // of a positive semidefinite matrix). One pass: a non-finite entry off the diagonal makes
  // its difference with the mirrored entry Inf or NaN, which fails the comparison.
  [[nodiscard]] bool valid_hessian(const Eigen::Matrix<double, N, N>& H) const noexcept {
    if (n_ == 0) return true;
    const double largest_diagonal = H.diagonal().cwiseAbs().maxCoeff();
    if (!std::isfinite(largest_diagonal)) return false;
    const double tolerance = 1e-12 * std::max(1.0, largest_diagonal);
    for (int j = 0; j < n_; ++j) {
      if (!std::isfinite(H(j, j))) return false;
      for (int i = j + 1; i < n_; ++i) {
        if (!(std::abs(H(i, j) - H(j, i)) <= tolerance)) return false;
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
    result.y.setZero();
    result.y_x.setZero();
    result.active_set.clear();
    // Aᵀy from the active rows only; the stationarity residual without the equalities,
    // Hx + g + Aᵀy + y_x, gives their multipliers.
    auto& products = kkt_products_;
    products.hx.noalias() = p.H * x_;
    products.a_t_y.setZero();
    for (int k = 0; k < q_; ++k) {
      const int code = active_code_(k);
      const int sigma = active_sigma_(k);
      // GI: ∇ = Σ u n with n = σa, so y = −σ u in the convention of kkt.hpp.
      const double y = -sigma * u_(k);
      if (code < n_ineq_) {
        result.y(code) = y;
        result.active_set.rows(code) = sigma > 0 ? active_side::lower : active_side::upper;
        products.a_t_y.noalias() += y * p.A.row(code).transpose();
      } else {
        result.y_x(code - n_ineq_) = y;
        result.active_set.bounds(code - n_ineq_) =
            sigma > 0 ? active_side::lower : active_side::upper;
      }
    }
    row_ = -(products.hx + p.g + products.a_t_y + result.y_x);
    elimination_.solve_transposed(row_, result.y_eq);
    products.aeq_t_y.noalias() = p.A_eq.transpose() * result.y_eq;
    products.aeq_x.noalias() = p.A_eq * x_;
    if (ax_current_) {
      products.a_x = ax_;
    } else {
      products.a_x.noalias() = p.A * x_;
    }
    result.objective = x_.dot(0.5 * products.hx + p.g);
    result.kkt =
        kkt_residuals_from_products(p, result.x, result.y_eq, result.y, result.y_x, products);
    if (status == QpStatus::optimal && !(result.kkt.max() <= settings_.certificate_tolerance)) {
      result.status = QpStatus::numerical_failure;
    }
    return result.status;
  }

  [[nodiscard]] bool violated(double rhs, double value) const noexcept {
    return rhs - value > settings_.primal_tolerance * std::max(1.0, std::abs(rhs));
  }

  // 1 / ‖row i of A‖, computed when first needed in a solve (few rows are ever violated).
  double inverse_row_norm(const ProblemType& p, int i) noexcept {
    if (inverse_row_norm_(i) < 0.0) {
      double norm = p.A.row(i).norm();
      if (!std::isfinite(norm)) norm = p.A.row(i).stableNorm();  // entries above ~1e154
      inverse_row_norm_(i) = 1.0 / std::max(norm, 1e-300);
    }
    return inverse_row_norm_(i);
  }

  // Picks the most violated inactive side (rows by distance, ‖a‖-scaled). Returns false if
  // none. Leaves A x in ax_.
  bool most_violated(const ProblemType& p, int& code, int& sigma) noexcept {
    ax_.noalias() = p.A * x_;
    ax_current_ = true;
    double worst = 0.0;
    code = -1;
    for (int i = 0; i < n_ineq_; ++i) {
      if (state_(i) != 0) continue;
      if (violated(p.l(i), ax_(i))) {
        const double distance = (p.l(i) - ax_(i)) * inverse_row_norm(p, i);
        if (distance > worst) {
          worst = distance;
          code = i;
          sigma = 1;
        }
      } else if (violated(-p.u(i), -ax_(i))) {
        const double distance = (ax_(i) - p.u(i)) * inverse_row_norm(p, i);
        if (distance > worst) {
          worst = distance;
          code = i;
          sigma = -1;
        }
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

  // Steps 1 and 2 up to the start: reduced Hessian, its factor, J = L⁻ᵀ.
  bool reduce(const ProblemType& p) noexcept {
    const int m = m_;
    const auto& Z = elimination_.null_space();
    // Z = P [X; I] (equality_elimination.hpp): with the columns of H and the rows of Z in
    // elimination order, HZ = H_basic X + H_free and ZᵀHZ = Xᵀ (HZ)_basic + (HZ)_free,
    // which skips the products with Z's identity block (for the controller's QP, 18
    // equalities and 30 free variables, that is 60 % of the flops).
    const int r = n_ - m;
    const auto& order = elimination_.variable_order();
    for (int j = 0; j < r; ++j) {
      H_basic_.col(j) = p.H.col(order(j));
      X_basic_.row(j).head(m) = Z.row(order(j));
    }
    for (int s = 0; s < m; ++s) HZ_.col(s) = p.H.col(order(r + s));
    HZ_.leftCols(m).noalias() += H_basic_.leftCols(r) * X_basic_.topLeftCorner(r, m);
    H_reduced_.resize(m, m);
    for (int s = 0; s < m; ++s) H_reduced_.row(s) = HZ_.row(order(r + s)).head(m);
    for (int j = 0; j < r; ++j) HZ_basic_.row(j).head(m) = HZ_.row(order(j)).head(m);
    H_reduced_.noalias() += X_basic_.topLeftCorner(r, m).transpose() * HZ_basic_.topLeftCorner(r, m);
    row_.noalias() = p.H * elimination_.particular_solution();
    row_ += p.g;
    g_reduced_.head(m) = Z.transpose().lazyProduct(row_);
    llt_.compute(H_reduced_);
    if (llt_.info() != Eigen::Success) return false;
    // J = L⁻ᵀ (upper triangular) by back substitution on its rows, Lᵀ J = I:
    //   J(i, :) = (e_iᵀ − Σ_{k>i} L(k, i) J(k, :)) / L(i, i),  J(k, :) zero left of k.
    // Whole rows of a row-major scratch (length N, zero outside the triangle) vectorise
    // without run-time lengths: at m = 30 this takes 5.1 thousand cycles, against 8.3 with
    // the rows' non-zero segments only, and more with Eigen's triangular solve against the
    // identity or with dot products column by column (host/qp/README.md).
    const auto& L = llt_.matrixLLT();  // lower triangle holds L
    for (int i = m - 1; i >= 0; --i) {
      auto row = J_rows_.row(i);
      row.setZero();
      row(i) = 1.0;
      for (int k = i + 1; k < m; ++k) row -= L(k, i) * J_rows_.row(k);
      row *= 1.0 / L(i, i);
    }
    reset_factorization();
    return true;
  }

  // Empties the working set: J = L⁻ᵀ (J_rows_ keeps it from reduce()), q = 0.
  void reset_factorization() noexcept {
    const int m = m_;
    for (int k = 0; k < q_; ++k) state_(active_code_(k)) = 0;
    q_ = 0;
    J_.topLeftCorner(m, m).template triangularView<Eigen::Upper>() =
        J_rows_.topLeftCorner(m, m);
    J_.topLeftCorner(m, m).template triangularView<Eigen::StrictlyLower>().setZero();
  }

  // The sides of `initial` (with a finite bound) in code order, into prior_code_/sigma_.
  void record_prior_sides(const ProblemType& p, const ActiveSetType& initial) noexcept {
    prior_count_ = 0;
    if (initial.rows.size() != n_ineq_ || initial.bounds.size() != n_) return;
    for (int code = 0; code < n_ineq_ + n_; ++code) {
      const std::int8_t side =
          code < n_ineq_ ? initial.rows(code) : initial.bounds(code - n_ineq_);
      if (side == active_side::inactive) continue;
      const int sigma = side == active_side::lower ? 1 : -1;
      if (std::isinf(side_rhs(p, code, sigma))) continue;
      prior_code_(prior_count_) = code;
      prior_sigma_(prior_count_) = static_cast<std::int8_t>(sigma);
      ++prior_count_;
    }
  }

  // Like most_violated, among the prior sides only.
  bool most_violated_prior(const ProblemType& p, int& code, int& sigma) noexcept {
    double worst = 0.0;
    code = -1;
    for (int k = 0; k < prior_count_; ++k) {
      const int c = prior_code_(k);
      if (state_(c) != 0) continue;
      const int s = prior_sigma_(k);
      const double rhs = side_rhs(p, c, s);
      const double value = side_dot(p, c, s, x_);
      if (!violated(rhs, value)) continue;
      const double distance = (rhs - value) * (c < n_ineq_ ? inverse_row_norm(p, c) : 1.0);
      if (distance > worst) {
        worst = distance;
        code = c;
        sigma = s;
      }
    }
    return code >= 0;
  }

  QpStatus run(const ProblemType& p, const ActiveSetType* initial, ResultType& result) noexcept {
    result.iterations = 0;
    q_ = 0;
    m_ = 0;
    state_.setZero();
    if (!valid(p)) return finish(p, result, QpStatus::invalid_input);
    inverse_row_norm_.setConstant(-1.0);  // not computed yet
    ax_current_ = false;

    // Step 1: equalities.
    if (!elimination_.compute(p.A_eq, p.b_eq, settings_.dependence_tolerance)) {
      x_ = elimination_.particular_solution();
      return finish(p, result, QpStatus::infeasible);
    }
    m_ = elimination_.free_dimension();
    if (!reduce(p)) return finish(p, result, QpStatus::invalid_input);

    // Step 3: warm start.
    prior_count_ = 0;
    if (initial != nullptr) record_prior_sides(p, *initial);
    for (int k = 0; k < prior_count_ && q_ < m_; ++k) {
      compute_d(p, prior_code_(k), prior_sigma_(k));
      add_to_factorization(prior_code_(k), prior_sigma_(k), 0.0);
    }
    solve_on_working_set(p);
    bool guided = false;  // prior sides enter first in step 4
    int drops = 0;
    while (true) {
      int worst = -1;
      double most_negative = 0.0;
      for (int k = 0; k < q_; ++k) {
        if (u_(k) < most_negative) {
          most_negative = u_(k);
          worst = k;
        }
      }
      if (worst < 0) break;
      if (result.iterations >= settings_.max_iterations) {
        return finish(p, result, QpStatus::iteration_limit);
      }
      if (drops == settings_.warm_start_drop_limit) {
        reset_factorization();
        solve_on_working_set(p);
        guided = true;
        break;
      }
      drop_from_factorization(worst);
      ++drops;
      ++result.iterations;
      solve_on_working_set(p);
    }
    if (!detail::all_finite(x_)) return finish(p, result, QpStatus::numerical_failure);

    // Step 4: Goldfarb–Idnani iterations.
    int code = -1;
    int sigma = 0;
    bool stepped = false;
    while (true) {
      if (guided && !most_violated_prior(p, code, sigma)) guided = false;
      if (!guided && !most_violated(p, code, sigma)) break;
      stepped = true;
      double multiplier = 0.0;  // of the entering side
      while (true) {
        if (result.iterations >= settings_.max_iterations) {
          return finish(p, result, QpStatus::iteration_limit);
        }
        compute_d(p, code, sigma);
        const int q = q_;
        const int m = m_;
        const double whole = d_.head(m).norm();
        const double outside2 = q < m ? d_.segment(q, m - q).squaredNorm() : 0.0;
        const double tol = settings_.dependence_tolerance * whole;
        const bool primal_step = outside2 > tol * tol && whole > 0.0;
        if (primal_step) {
          z_.head(m).noalias() = J_.block(0, q, m, m - q) * d_.segment(q, m - q);
        }
        solve_r(q);
        // Dual step length: the first multiplier to reach zero.
        double t1 = kInfinity;
        int blocking = -1;
        for (int k = 0; k < q; ++k) {
          if (r_(k) > 0.0) {
            const double ratio = u_(k) / r_(k);
            if (ratio < t1) {
              t1 = ratio;
              blocking = k;
            }
          }
        }
        const double slack = side_dot(p, code, sigma, x_) - side_rhs(p, code, sigma);
        const double t2 = primal_step ? std::max(0.0, -slack / outside2) : kInfinity;
        if (!primal_step && blocking < 0) return finish(p, result, QpStatus::infeasible);
        const double t = std::min(t1, t2);
        if (!std::isfinite(t)) return finish(p, result, QpStatus::numerical_failure);
        if (primal_step) {
          w_.head(m) += t * z_.head(m);
          update_x();
        }
        u_.head(q) -= t * r_.head(q);
        multiplier += t;
        ++result.iterations;
        if (primal_step && t2 <= t1) {
          // d_ still holds JᵀZᵀn: J has not changed since compute_d.
          if (!add_to_factorization(code, sigma, multiplier)) {
            return finish(p, result, QpStatus::numerical_failure);
          }
          break;
        }
        u_(blocking) = 0.0;
        drop_from_factorization(blocking);
      }
    }

    // Step 5: polish from the factorisation (unless x and u come from it already: no step
    // was taken since the warm start) and certify.
    if (stepped) {
      solve_on_working_set(p);
      for (int k = 0; k < q_; ++k) u_(k) = std::max(u_(k), 0.0);
    }
    if (!detail::all_finite(x_)) return finish(p, result, QpStatus::numerical_failure);
    return finish(p, result, QpStatus::optimal);
  }

  Settings settings_{};
  int n_ = 0;
  int n_eq_ = 0;
  int n_ineq_ = 0;
  int m_ = 0;  // reduced dimension: N − rank(A_eq)
  int q_ = 0;  // size of the working set

  EqualityElimination<N, NEq> elimination_;
  Matrix HZ_;
  Matrix H_basic_;   // columns of H of the basic variables (first rank(A_eq) columns used)
  Matrix X_basic_;   // rows of Z of the basic variables
  Matrix HZ_basic_;  // rows of HZ of the basic variables
  ReducedMatrix H_reduced_;
  Eigen::LLT<ReducedMatrix> llt_;
  Matrix J_;  // top-left m × m used
  Eigen::Matrix<double, N, N, (N == 1 ? Eigen::ColMajor : Eigen::RowMajor)> J_rows_;  // scratch
  Matrix R_;
  Vector x_;
  Vector w_;
  Vector g_reduced_;
  Vector d_;
  Vector z_;
  Vector r_;
  Vector u_;  // multipliers of the working set (GI sign: ∇ = Σ u n)
  Vector b_active_;
  Vector work_;
  Vector work2_;
  Vector normal_;
  Vector row_;
  Eigen::Matrix<int, N, 1> active_code_;
  Eigen::Matrix<int, N, 1> active_sigma_;
  Eigen::Matrix<double, NIneq, 1> ax_;
  Eigen::Matrix<double, NIneq, 1> inverse_row_norm_;  // < 0: not computed in this solve
  bool ax_current_ = false;                           // ax_ = A x_ for the current x_
  // The sides of the warm start's active set (step 3).
  Eigen::Matrix<int, detail::add_sizes(NIneq, N), 1> prior_code_;
  Eigen::Matrix<std::int8_t, detail::add_sizes(NIneq, N), 1> prior_sigma_;
  int prior_count_ = 0;
  Eigen::Matrix<std::int8_t, detail::add_sizes(NIneq, N), 1> state_;  // side active per code
  KktProducts<N, NEq, NIneq> kkt_products_;
};

}  // namespace ergolift::qp
