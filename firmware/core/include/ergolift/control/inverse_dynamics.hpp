#pragma once
// Task-space inverse coupled dynamics (paper, Section III-C), for one agent a:
//   Λ_a τ_a = b_a(f),   Λ_a = J_a M_a⁻¹ B_a,
//   b_a(f) = −J_a M_a⁻¹ (J_aᵀ f_a − h_a) + J_o,a ν̇_o(f) − (J̇ν_a − J̇ν_o,a),
//   τ_a = Λ_a† b_a(f) + N_Λ τ_0,a = τ_0,a + Λ_a† (b_a(f) − Λ_a τ_0,a),
//   τ_0,a = h_s,a − J_s,aᵀ f_a − (postural feedback),
// where the object's acceleration follows from the grasp wrenches,
//   ν̇_o(f) = M_o⁻¹ (−Σ_grasps J_o,iᵀ f_i − h_o) = P_o f + p_o.
// Every term is affine in the wrench vector f, so the torques are τ_a = T_a f + t_a: the
// QP's variable is f alone. Λ's block structure is used: an agent's contacts move only its
// own joints (M and B are block diagonal), so Λ = blkdiag(Λ_robot, Λ_human).
#include <algorithm>
#include <array>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "ergolift/control/agent_dynamics.hpp"

namespace ergolift::control {

namespace detail {

// Columns rounded up to a whole number of 64-byte vectors.
constexpr int padded_columns(int n) { return (n + 7) / 8 * 8; }

// X ← K⁻¹ X for K = L Lᵀ, by forward and back substitution on the rows of a row-major X,
// whose padded rows vectorise whole. At the person's size (Λ 24 × 29) the whole damped
// pseudo-inverse took 4.2 µs this way and 6.9 µs with Eigen's LLT::solve (measured).
template <int R, int W>
inline void cholesky_solve_rows(const Eigen::Matrix<double, R, R>& L,
                                Eigen::Matrix<double, R, W, Eigen::RowMajor>& X) noexcept {
  for (int i = 0; i < R; ++i) {
    for (int j = 0; j < i; ++j) X.row(i) -= L(i, j) * X.row(j);
    X.row(i) *= 1.0 / L(i, i);
  }
  for (int i = R - 1; i >= 0; --i) {
    X.row(i) *= 1.0 / L(i, i);
    for (int j = 0; j < i; ++j) X.row(j) -= L(i, j) * X.row(i);
  }
}

}  // namespace detail

// A† of a fixed-size matrix, damped by `damping` relative to its mean squared singular
// value; exact for full-rank matrices up to that damping, smooth through rank loss:
//   R ≥ C:  A† = (AᵀA + δI)⁻¹ Aᵀ,   R < C:  A† = Aᵀ (AAᵀ + δI)⁻¹.
// The damped Gram matrix is positive definite (δ > 0), so Cholesky needs no pivoting.
template <int R, int C>
inline void damped_pseudo_inverse(const Eigen::Matrix<double, R, C>& A, double damping,
                                  Eigen::Matrix<double, C, R>& A_pinv) noexcept {
  constexpr int K = R >= C ? C : R;   // size of the Gram matrix
  constexpr int W = R >= C ? R : C;   // right-hand sides
  Eigen::Matrix<double, K, K> gram;
  Eigen::Matrix<double, K, detail::padded_columns(W), Eigen::RowMajor> X;
  X.setZero();
  if constexpr (R >= C) {
    gram.noalias() = A.transpose() * A;
    X.template leftCols<W>() = A.transpose();
  } else {
    gram.noalias() = A * A.transpose();
    X.template leftCols<W>() = A;
  }
  gram.diagonal().array() += damping * std::max(gram.trace() / K, 1e-12);
  Eigen::LLT<Eigen::Matrix<double, K, K>> llt(gram);
  const Eigen::Matrix<double, K, K> L = llt.matrixL();
  detail::cholesky_solve_rows(L, X);
  if constexpr (R >= C) {
    A_pinv = X.template leftCols<W>();
  } else {
    A_pinv = X.template leftCols<W>().transpose();
  }
}

// The W⁻¹-weighted damped pseudo-inverse A# = W Aᵀ (A W Aᵀ + δI)⁻¹ (W symmetric positive
// definite), which minimises ‖A x − y‖² + δ xᵀW⁻¹x; δ is `damping` relative to the mean
// diagonal of A W Aᵀ. Zero rows of A give zero columns of A#.
template <int R, int C>
inline void weighted_damped_pseudo_inverse(const Eigen::Matrix<double, R, C>& A,
                                           const Eigen::Matrix<double, C, C>& W, double damping,
                                           Eigen::Matrix<double, C, R>& A_pinv) noexcept {
  Eigen::Matrix<double, C, R> W_AT;
  W_AT.noalias() = W * A.transpose();
  Eigen::Matrix<double, R, R> gram;
  gram.noalias() = A * W_AT;
  gram.diagonal().array() += damping * std::max(gram.trace() / R, 1e-12);
  Eigen::Matrix<double, R, detail::padded_columns(C), Eigen::RowMajor> X;
  X.setZero();
  X.template leftCols<C>() = W_AT.transpose();
  Eigen::LLT<Eigen::Matrix<double, R, R>> llt(gram);
  const Eigen::Matrix<double, R, R> L = llt.matrixL();
  detail::cholesky_solve_rows(L, X);
  A_pinv = X.template leftCols<C>().transpose();
}

// The object's acceleration as an affine map of the wrenches: ν̇_o = P_o f + p_o.
template <class ObjectModel, int NC>
struct ObjectAcceleration {
  Eigen::Matrix<double, 6, 6 * NC> P;
  Vector6d p;

  void update(const ObjectDynamics<ObjectModel, NC>& obj,
              const std::array<bool, NC>& is_grasp) noexcept {
    for (int i = 0; i < NC; ++i) {
      if (is_grasp[i])
        P.template middleCols<6>(6 * i) = -obj.M_llt.solve(obj.J_handle[i].transpose());
      else
        P.template middleCols<6>(6 * i).setZero();
    }
    p = -obj.M_llt.solve(obj.h);
  }
};

// τ_a = T f + t for one agent with NCa contacts among NC, of which NCr reach its torques
// (CoupledSizes::reaching_*): T is computed on those columns only (Tr) and is zero on the
// others, which for the paper's scene (8 contacts, 6 reaching) saves a quarter of every
// product and, in the QP's Hessian, almost half.
template <class Model, int NCa, int NC, int NCr>
struct AgentTorqueMap {
  static constexpr int nv = Model::nv;
  static constexpr int nj = Model::n_joints;
  static constexpr int nk = 6 * NCa;
  static constexpr int nf = 6 * NC;
  static constexpr int nr = 6 * NCr;

  Eigen::Matrix<double, nj, nf> T = Eigen::Matrix<double, nj, nf>::Zero();
  Eigen::Matrix<double, nj, 1> t;
  Eigen::Matrix<double, nj, nr> Tr;  // the columns of T of the reaching contacts

  // Scratch, kept here so that nothing lives on a large stack frame.
  Eigen::Matrix<double, nk, nj> Lambda;
  Eigen::Matrix<double, nj, nk> Lambda_pinv;
  Eigen::Matrix<double, nk, nk> G;
  Eigen::Matrix<double, nk, 6> J_obj;
  Eigen::Matrix<double, 6, nr> P_r;  // the object's P_o on the reaching columns
  Eigen::Matrix<double, nk, nr> Br;
  Eigen::Matrix<double, nk, 1> b0;
  Eigen::Matrix<double, nj, nk> E_own;  // −J_sᵀ of the own contacts
  Eigen::Matrix<double, nk, nk> Lambda_E_own;
  Eigen::Matrix<double, nk, nr> Rr;
  Eigen::Matrix<double, nr, nr> H_r;
  Eigen::Matrix<double, nr, 1> g_r;
  std::array<int, NCr> reaching_{};
  std::array<int, NCa> own_column{};  // own contact k is reaching contact own_column[k]

  // `contacts` maps this agent's k-th contact to its global index, `reaching` lists the
  // reaching contacts (global indices, ascending, a superset of `contacts`); `tau0_const`
  // is the constant part of τ_0; `point_rows` marks the agent's contacts held at a point.
  //
  // Without `M_bar` (the paper's form) τ_0 = tau0_const − J_sᵀ f and Λ† is Euclidean.
  // With the joint-space inertia M̄ = M_ss − M_sb M_bb⁻¹ M_bs of a floating-base agent the
  // split is dynamically consistent: Λ# = M̄ Λᵀ (Λ M̄ Λᵀ)⁻¹, whose joint accelerations
  // (s̈ = M̄⁻¹ τ + [M⁻¹(Jᵀf − h)]_s) are M̄-orthogonal to every acceleration the null space
  // can make, and τ_0 = M̄ (s̈_0 − [M⁻¹(Jᵀf − h)]_s) = tau0_const − M̄ [M⁻¹Jᵀ]_s f, with
  // tau0_const = M̄ ([M⁻¹h]_s + s̈_0). The null space then gives the accelerations the
  // M̄-closest to s̈_0 that the contacts allow, and the wrenches f cannot move it.
  void update(const AgentDynamics<Model, NCa>& dyn, const std::array<int, NCa>& contacts,
              const std::array<int, NCr>& reaching,
              const std::array<Eigen::Matrix<double, 6, 6>, NC>& J_handle,
              const std::array<Vector6d, NC>& Jdot_nu_handle,
              const Eigen::Matrix<double, 6, nf>& P_o, const Vector6d& p_o,
              const Eigen::Matrix<double, nj, 1>& tau0_const, double damping,
              const std::array<bool, NCa>& point_rows,
              const Eigen::Matrix<double, nj, nj>* M_bar = nullptr) noexcept {
    reaching_ = reaching;
    G.noalias() = dyn.J * dyn.Minv_JT;
    Lambda = dyn.Minv_JT.template bottomRows<nj>().transpose();
    for (int c = 0; c < NCr; ++c) P_r.template middleCols<6>(6 * c) = P_o.template middleCols<6>(6 * reaching[c]);
    for (int k = 0; k < NCa; ++k) {
      const int i = contacts[k];
      int c = 0;
      while (reaching[c] != i) ++c;
      own_column[k] = c;
      J_obj.template middleRows<6>(6 * k) = J_handle[i];
      b0.template segment<6>(6 * k) =
          -(dyn.Jdot_nu.template segment<6>(6 * k) - Jdot_nu_handle[i]);
      if (!M_bar)
        E_own.template middleCols<6>(6 * k) =
            -dyn.J.template block<6, nj>(6 * k, nv - nj).transpose();
    }
    if (M_bar) E_own.noalias() = -(*M_bar) * dyn.Minv_JT.template bottomRows<nj>();
    // B f + b0 with B = −G on the own columns plus J_obj P_o.
    Br.noalias() = J_obj * P_r;
    for (int k = 0; k < NCa; ++k)
      Br.template middleCols<6>(6 * own_column[k]) -= G.template middleCols<6>(6 * k);
    b0.noalias() += dyn.J * dyn.Minv_h;
    b0.noalias() += J_obj * p_o;

    // A point hold constrains the hand's position only: its rotational rows leave Λ τ = b.
    // Zero rows drop out of the damped pseudo-inverse exactly (their columns of Λ† are 0).
    for (int k = 0; k < NCa; ++k)
      if (point_rows[k]) {
        Lambda.template middleRows<3>(6 * k + 3).setZero();
        Br.template middleRows<3>(6 * k + 3).setZero();
        b0.template segment<3>(6 * k + 3).setZero();
      }
    if (M_bar)
      weighted_damped_pseudo_inverse(Lambda, *M_bar, damping, Lambda_pinv);
    else
      damped_pseudo_inverse(Lambda, damping, Lambda_pinv);
    // T = E + Λ†(B − Λ E), E non-zero on the own columns only.
    Lambda_E_own.noalias() = Lambda * E_own;
    Rr = Br;
    for (int k = 0; k < NCa; ++k)
      Rr.template middleCols<6>(6 * own_column[k]) -= Lambda_E_own.template middleCols<6>(6 * k);
    Tr.noalias() = Lambda_pinv * Rr;
    for (int k = 0; k < NCa; ++k)
      Tr.template middleCols<6>(6 * own_column[k]) += E_own.template middleCols<6>(6 * k);
    for (int c = 0; c < NCr; ++c) T.template middleCols<6>(6 * reaching[c]) = Tr.template middleCols<6>(6 * c);
    b0.noalias() -= Lambda * tau0_const;
    t = tau0_const;
    t.noalias() += Lambda_pinv * b0;
  }

  // H += w TᵀT and g += w Tᵀt (the agent's share of the weighted torque norm), from Tr.
  template <int NF>
  void add_torque_cost(double w, Eigen::Matrix<double, NF, NF>& H,
                       Eigen::Matrix<double, NF, 1>& g) noexcept {
    static_assert(NF == nf);
    H_r.noalias() = w * Tr.transpose() * Tr;
    g_r.noalias() = w * Tr.transpose() * t;
    // `reaching` is ascending, so the reaching columns keep their order in f.
    for (int c = 0; c < NCr; ++c) {
      const int i = reaching_[c];
      g.template segment<6>(6 * i) += g_r.template segment<6>(6 * c);
      for (int d = 0; d < NCr; ++d)
        H.template block<6, 6>(6 * i, 6 * reaching_[d]) += H_r.template block<6, 6>(6 * c, 6 * d);
    }
  }
};

}  // namespace ergolift::control
