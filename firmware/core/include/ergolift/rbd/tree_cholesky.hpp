#pragma once
// M = LᵀL for the mass matrix of a kinematic tree, with L lower triangular and no fill-in:
// Featherstone's LTL factorisation ("Efficient factorization of the joint-space inertia
// matrix for branched kinematic trees", IJRR 24(6), 2005; RBDA §6.5).
//
// M(i, j) is non-zero only when velocity i is an ancestor of velocity j or the reverse (the
// base's six velocities are a chain at the root). Factoring from the leaves to the root
// keeps L in that pattern, so the factorisation costs Σ depth² / 2 and each solve Σ depth
// operations per right-hand side, instead of nv³/3 and nv² for a dense Cholesky, and rows
// of a row-major right-hand side vectorise over the columns. In the controller (M⁻¹Jᵀ and
// M⁻¹h of both agents) it halved the dynamics part of the tick, 23 → 11.5 µs at the median
// (`ergolift-rt bench`).
#include <array>
#include <cmath>

#include <Eigen/Core>

#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::rbd {

// λ: the parent of each velocity index (−1 at the root). The base velocities form a chain;
// a joint's parent velocity is its parent body's joint, or the last base velocity.
template <class Model>
constexpr std::array<int, Model::nv> velocity_parents() noexcept {
  std::array<int, Model::nv> lambda{};
  for (int i = 0; i < detail::base_dofs<Model>; ++i) lambda[i] = i - 1;
  for (int b = 1; b < Model::n_bodies; ++b) {
    const int p = Model::parent[b];
    lambda[detail::joint_velocity_index<Model>(b)] =
        p == 0 ? detail::base_dofs<Model> - 1 : detail::joint_velocity_index<Model>(p);
  }
  return lambda;
}

template <class Model>
class TreeCholesky {
 public:
  static constexpr int nv = Model::nv;
  static constexpr std::array<int, nv> lambda = velocity_parents<Model>();

  TreeCholesky() noexcept { L_.setZero(); }

  // Reads the lower triangle of M, which is zero off the tree's pattern (as mass_matrix()
  // gives it). Returns false (and leaves the factor unusable) unless M is positive definite.
  bool compute(const MassMatrix<Model>& M) noexcept {
    L_.template triangularView<Eigen::Lower>() = M;
    for (int k = nv - 1; k >= 0; --k) {
      const double pivot = L_(k, k);
      if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
      const double d = std::sqrt(pivot);
      L_(k, k) = d;
      inverse_diagonal_(k) = 1.0 / d;
      for (int i = lambda[k]; i >= 0; i = lambda[i]) L_(k, i) *= inverse_diagonal_(k);
      for (int i = lambda[k]; i >= 0; i = lambda[i]) {
        const double l_ki = L_(k, i);
        for (int j = i; j >= 0; j = lambda[j]) L_(i, j) -= l_ki * L_(k, j);
      }
    }
    return true;
  }

  // X ← L⁻ᵀ X (solves Lᵀ Y = X). X has nv rows; row-major X vectorises.
  template <typename Derived>
  void apply_inverse_transpose(Eigen::MatrixBase<Derived>& X) const noexcept {
    for (int i = nv - 1; i >= 0; --i) {
      X.row(i) *= inverse_diagonal_(i);
      for (int j = lambda[i]; j >= 0; j = lambda[j]) X.row(j) -= L_(i, j) * X.row(i);
    }
  }

  // X ← L⁻¹ X (solves L Y = X).
  template <typename Derived>
  void apply_inverse(Eigen::MatrixBase<Derived>& X) const noexcept {
    for (int i = 0; i < nv; ++i) {
      for (int j = lambda[i]; j >= 0; j = lambda[j]) X.row(i) -= L_(i, j) * X.row(j);
      X.row(i) *= inverse_diagonal_(i);
    }
  }

  // X ← M⁻¹ X = L⁻¹ L⁻ᵀ X.
  template <typename Derived>
  void solve_in_place(Eigen::MatrixBase<Derived>& X) const noexcept {
    apply_inverse_transpose(X);
    apply_inverse(X);
  }

  // L (lower triangular, zero off the tree's pattern).
  [[nodiscard]] const MassMatrix<Model>& factor() const noexcept { return L_; }

 private:
  MassMatrix<Model> L_;
  Eigen::Matrix<double, nv, 1> inverse_diagonal_;
};

}  // namespace ergolift::rbd
