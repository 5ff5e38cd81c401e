#pragma once
// Elimination of the equality constraints A_eq x = b_eq of a QP (variable reduction).
//
// Gaussian elimination with partial pivoting on A_eqᵀ picks r = rank(A_eq) basic variables
// and r independent equalities. Then every solution of the equalities is
//   x = x_p + Z w,   w ∈ R^(N−r),   Z = P [−U₁⁻¹U₂; I]
// where U = [U₁ U₂] is the eliminated (upper trapezoidal) A_eq and P the variable ordering.
// Dependent equalities must agree with the independent ones (else: inconsistent), and get a
// zero multiplier. A rank test at `rank_tolerance` relative to the largest entry of A_eq
// decides dependence.
//
// Storage: E holds A_eqᵀ in the pivoted order, overwritten by Uᵀ (on and below its
// diagonal; zero above), L the elimination multipliers. All members are fixed size, and the
// updates run over whole columns (compile-time length) because the entries above the
// diagonal of E are exact zeros.

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace ergolift::qp {

template <int N, int NEq>
class EqualityElimination {
 public:
  using NullSpaceBasis = Eigen::Matrix<double, N, Eigen::Dynamic, Eigen::ColMajor, N, N>;

  void resize(int n, int n_eq) {
    n_ = n;
    n_eq_ = n_eq;
    E_.setZero(n, n_eq);
    L_.setZero(n_eq, n_eq);
    rhs_.setZero(n_eq);
    var_order_.setZero(n);
    eq_order_.setZero(n_eq);
    x_p_.setZero(n);
    Z_.setZero(n, n);
    work_.setZero(n);
    Xt_.setZero(n, n);
  }

  // Returns false if the equalities are inconsistent.
  template <typename MatrixEq, typename VectorEq>
  bool compute(const MatrixEq& A_eq, const VectorEq& b_eq, double rank_tolerance) noexcept {
    if constexpr (NEq == 0) {
      (void)A_eq;
      (void)b_eq;
      (void)rank_tolerance;
      rank_ = 0;
      for (int i = 0; i < n_; ++i) var_order_(i) = i;
      x_p_.setZero();
      Z_.setIdentity(n_, n_);
      return true;
    } else {
      const int n = n_;
      const int m = n_eq_;
      E_ = A_eq.transpose();
      rhs_ = b_eq;
      for (int i = 0; i < n; ++i) var_order_(i) = i;
      for (int c = 0; c < m; ++c) eq_order_(c) = c;
      const double largest = m > 0 ? E_.cwiseAbs().maxCoeff() : 0.0;
      const double threshold = rank_tolerance * std::max(largest, 1e-300);
      // Equalities in the given order; for each, the variable with the largest coefficient
      // (partial pivoting). An equality whose remaining coefficients are all below the
      // threshold depends on the previous ones: it moves behind the independent ones.
      int k = 0;
      int last = m;  // equalities [last, m) are dependent
      while (k < last && k < n) {
        Eigen::Index row = 0;
        const double best = E_.col(k).tail(n - k).cwiseAbs().maxCoeff(&row);
        if (!(best > threshold)) {
          --last;
          if (last != k) {
            E_.col(k).swap(E_.col(last));
            std::swap(rhs_(k), rhs_(last));
            std::swap(eq_order_(k), eq_order_(last));
          }
          continue;
        }
        swap_rows(k, k + static_cast<int>(row));
        const double inverse_pivot = 1.0 / E_(k, k);
        // Two pivots per pass where the next one is sound: the update of the remaining
        // columns is bound by stores, and one pass for both halves them (the benchmark's
        // 48 × 32 elimination: 4.2 instead of 5.5 thousand cycles).
        const int next = k + 1;
        if (next >= m) {
          ++k;
          continue;
        }
        eliminate(k, next, inverse_pivot);
        bool pair = false;
        if (next < last && next < n) {
          const double best_next = E_.col(next).tail(n - next).cwiseAbs().maxCoeff(&row);
          if (best_next > threshold) {
            swap_rows(next, next + static_cast<int>(row));
            pair = true;
          }
        }
        if (!pair) {
          for (int c = next + 1; c < m; ++c) eliminate(k, c, inverse_pivot);
          ++k;
          continue;
        }
        const double inverse_pivot_next = 1.0 / E_(next, next);
        for (int c = next + 1; c < m; ++c) {
          const double f = E_(k, c) * inverse_pivot;
          const double f_next = (E_(next, c) - f * E_(next, k)) * inverse_pivot_next;
          E_.col(c) -= f * E_.col(k) + f_next * E_.col(next);
          E_(k, c) = 0.0;
          E_(next, c) = 0.0;
          L_(c, k) = f;
          L_(c, next) = f_next;
          rhs_(c) -= f * rhs_(k) + f_next * rhs_(next);
        }
        k += 2;
      }
      rank_ = k;
      const int r = rank_;
      // Dependent equalities: their reduced right-hand side must vanish.
      const double rhs_scale = std::max(1.0, m > 0 ? b_eq.cwiseAbs().maxCoeff() : 0.0);
      for (int c = r; c < m; ++c) {
        if (std::abs(rhs_(c)) > 1e3 * rank_tolerance * rhs_scale) return false;
      }
      // x_p: basic variables from U₁ x_B = rhs, the others zero.
      work_.head(r) = rhs_.head(r);
      for (int j = r - 1; j >= 0; --j) {
        const double xj = work_(j) / E_(j, j);
        work_(j) = xj;
        // U₁(i, j) = E(j, i) for i < j: a row of E (strided, r is small).
        for (int i = 0; i < j; ++i) work_(i) -= E_(j, i) * xj;
      }
      x_p_.setZero();
      for (int j = 0; j < r; ++j) x_p_(var_order_(j)) = work_(j);
      // Z: rows of the basic variables hold −U₁⁻¹U₂, the free ones the identity.
      const int free = n - r;
      Z_.resize(n, free);
      Z_.setZero();
      // X = U₁⁻¹U₂ by back substitution on its rows, kept as the columns of Xᵀ (only their
      // last n − r entries are used; a compile-time length when A_eq has full rank).
      constexpr int kFullRankFree = (N > 0 && NEq >= 0 && NEq < N) ? N - NEq : Eigen::Dynamic;
      if (kFullRankFree != Eigen::Dynamic && free == kFullRankFree) {
        solve_x<kFullRankFree>(r, free);
      } else {
        solve_x<Eigen::Dynamic>(r, free);
      }
      for (int j = 0; j < r; ++j) {
        Z_.row(var_order_(j)) = -Xt_.col(j).segment(r, free).transpose();
      }
      for (int s = 0; s < free; ++s) Z_(var_order_(r + s), s) = 1.0;
  return true;
    }
  }

  // Multipliers y of the equalities such that A_eqᵀ y = v (v in the range of A_eqᵀ);
  // dependent equalities get zero.
  template <typename VectorN, typename VectorEq>
  void solve_transposed(const VectorN& v, VectorEq& y) noexcept {
    if constexpr (NEq == 0) {
      (void)v;
      (void)y;
    } else {
      const int r = rank_;
      // Uᵀ t = (P v)_B: forward substitution, Uᵀ(j, k) = E(j, k) for j ≥ k.
      for (int k = 0; k < r; ++k) work_(k) = v(var_order_(k));
      for (int k = 0; k < r; ++k) {
        const double tk = work_(k) / E_(k, k);
        work_(k) = tk;
        work_.segment(k + 1, r - k - 1) -= tk * E_.col(k).segment(k + 1, r - k - 1);
      }
      // Lᵀ ŷ = t with ŷ = 0 for dependent equalities (Lᵀ unit upper triangular): backward.
      for (int k = r - 2; k >= 0; --k) {
        work_(k) -= L_.col(k).segment(k + 1, r - k - 1).dot(work_.segment(k + 1, r - k - 1));
      }
      y.setZero();
      for (int c = 0; c < r; ++c) y(eq_order_(c)) = work_(c);
    }
  }

  [[nodiscard]] int rank() const noexcept { return rank_; }
  [[nodiscard]] int free_dimension() const noexcept { return n_ - rank_; }
  [[nodiscard]] const Eigen::Matrix<double, N, 1>& particular_solution() const noexcept {
    return x_p_;
  }
  [[nodiscard]] const NullSpaceBasis& null_space() const noexcept { return Z_; }
  // Variables in elimination order: the first rank() are basic, variable order(rank() + s)
  // is free and Z's row for it is the unit vector e_s (so Z = P [X; I]).
  [[nodiscard]] const Eigen::Matrix<int, N, 1>& variable_order() const noexcept {
    return var_order_;
  }

 private:
  // Variables i and j swap places in the elimination order.
  void swap_rows(int i, int j) noexcept {
    if (i == j) return;
    E_.row(i).swap(E_.row(j));
    std::swap(var_order_(i), var_order_(j));
  }
  // Equality c loses variable k with pivot E(k, k) = 1 / inverse_pivot.
  void eliminate(int k, int c, double inverse_pivot) noexcept {
    const double f = E_(k, c) * inverse_pivot;
    E_.col(c) -= f * E_.col(k);
    E_(k, c) = 0.0;
    L_(c, k) = f;
    rhs_(c) -= f * rhs_(k);
  }

  // X.row(j) = (U₂.row(j) − Σ_{i>j} U₁(j,i) X.row(i)) / U₁(j,j), with U₂.row(j)ᵀ = E(r:n, j)
  // and U₁(j, i) = E(i, j).
  template <int Free>
  void solve_x(int r, int free) noexcept {
    const auto tail = [&](auto&& v) {
      if constexpr (Free == Eigen::Dynamic) {
        return v.tail(free);
      } else {
        return v.template tail<Free>();
      }
    };
    for (int j = r - 1; j >= 0; --j) {
      auto xt = tail(Xt_.col(j));
      xt = tail(E_.col(j));
      for (int i = j + 1; i < r; ++i) xt -= E_(i, j) * tail(Xt_.col(i));
      xt /= E_(j, j);
    }
  }

  int n_ = 0;
  int n_eq_ = 0;
  int rank_ = 0;
  Eigen::Matrix<double, N, NEq> E_;
  Eigen::Matrix<double, NEq, NEq> L_;
  Eigen::Matrix<double, NEq, 1> rhs_;
  Eigen::Matrix<int, N, 1> var_order_;
  Eigen::Matrix<int, NEq, 1> eq_order_;
  Eigen::Matrix<double, N, 1> x_p_;
  NullSpaceBasis Z_;
  Eigen::Matrix<double, N, N> Xt_;
  Eigen::Matrix<double, N, 1> work_;

};

}  // namespace ergolift::qp
