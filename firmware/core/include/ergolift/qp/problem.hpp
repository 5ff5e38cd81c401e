#pragma once
// One instance of the dense strictly convex QP
//
//   minimise   ½ xᵀ H x + gᵀ x
//   subject to A_eq x = b_eq,   l ≤ A x ≤ u,   lx ≤ x ≤ ux
//
// H must be symmetric positive definite (in the controller H is WᵀW plus a regularisation).
// A bound equal to -infinity (lower) or +infinity (upper) means that side is absent, so a
// row of A can be one-sided or two-sided; l = u makes the row an equality-like pair.
//
// Sizes are template parameters: N variables, NEq equalities, NIneq general inequality rows.
// Eigen::Dynamic is accepted for any of them (host tools); then call resize() once at setup.
//
// A and A_eq are stored row by row: the solver reads constraints one row at a time (a side
// entering the working set, its right-hand side, Aᵀy over the active rows), which column by
// column would be a strided read each time (bench_qp: 1.4 µs of a 21 µs warm solve).

#include <Eigen/Core>

namespace ergolift::qp {

template <int N, int NEq, int NIneq>
struct Problem {
  Eigen::Matrix<double, N, N> H;
  Eigen::Matrix<double, N, 1> g;
  Eigen::Matrix<double, NEq, N, (N == 1 ? Eigen::ColMajor : Eigen::RowMajor)> A_eq;
  Eigen::Matrix<double, NEq, 1> b_eq;
  Eigen::Matrix<double, NIneq, N, (N == 1 ? Eigen::ColMajor : Eigen::RowMajor)> A;
  Eigen::Matrix<double, NIneq, 1> l;
  Eigen::Matrix<double, NIneq, 1> u;
  Eigen::Matrix<double, N, 1> lx;
  Eigen::Matrix<double, N, 1> ux;

  // Sizes; a no-op for fixed sizes (which must match), allocates for dynamic ones.
  void resize(int n, int n_eq, int n_ineq) {
    H.resize(n, n);
    g.resize(n);
    A_eq.resize(n_eq, n);
    b_eq.resize(n_eq);
    A.resize(n_ineq, n);
    l.resize(n_ineq);
    u.resize(n_ineq);
    lx.resize(n);
    ux.resize(n);
  }

  [[nodiscard]] int num_variables() const noexcept { return static_cast<int>(H.rows()); }
  [[nodiscard]] int num_equalities() const noexcept { return static_cast<int>(A_eq.rows()); }
  [[nodiscard]] int num_inequalities() const noexcept { return static_cast<int>(A.rows()); }

  // ½ xᵀ H x + gᵀ x
  template <typename Vector>
  [[nodiscard]] double objective(const Vector& x) const noexcept {
    return 0.5 * x.dot(H * x) + g.dot(x);
  }
};

}  // namespace ergolift::qp
