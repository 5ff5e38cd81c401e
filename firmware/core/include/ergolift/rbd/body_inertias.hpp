#pragma once
// Body and subtree (composite) inertias at the base origin B in inertial axes, computed on
// demand from the poses written by forward_kinematics() and cached in the workspace until
// the next forward_kinematics().
//
// A spatial inertia at B is (m, h_B, I_B): mass, first moment m * (p_C - p_B) and rotational
// inertia about B. For a twist (omega, v_B) its momentum is
//   linear  = m * v_B + omega x h_B,
//   angular = I_B * omega + h_B x v_B   (about B),
// and subtree inertias are plain sums over bodies.
#include <Eigen/Core>

#include "ergolift/rbd/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::rbd::detail {

// Mass and first moment of every subtree (enough for gravity and the centre of mass).
template <class Model>
inline void update_subtree_mass(Workspace<Model>& ws) noexcept {
  if (ws.subtree_mass_valid) return;
  static_for<0, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    constexpr double m = Model::mass[b];
    ws.m_subtree[b] = m;
    if constexpr (m == 0.0) {
      ws.h_B[b].setZero();
    } else {
      Eigen::Vector3d c = ws.p_BBb[b];
      if constexpr (!is_zero(Model::p_BC[b])) c += ws.R_IB[b] * to_eigen(Model::p_BC[b]);
      ws.h_B[b] = m * c;
    }
    ws.h_B_subtree[b] = ws.h_B[b];
  });
  static_for_reverse<1, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    constexpr int p = Model::parent[b];
    ws.m_subtree[p] += ws.m_subtree[b];
    ws.h_B_subtree[p] += ws.h_B_subtree[b];
  });
  ws.subtree_mass_valid = true;
}

// Rotational inertia of every body about B, inertial axes (needs update_subtree_mass()).
template <class Model>
inline void update_body_inertias(Workspace<Model>& ws) noexcept {
  if (ws.inertias_valid) return;
  update_subtree_mass(ws);
  static_for<0, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    constexpr double m = Model::mass[b];
    constexpr Sym3 Ic = Model::I_C[b];
    const Eigen::Matrix3d& R = ws.R_IB[b];
    Eigen::Matrix3d I;
    // Rotate the inertia about the centre of mass to inertial axes: R * I_C * R^T.
    if constexpr (is_diagonal(Ic)) {
      I.noalias() = (Ic[0] * R.col(0)) * R.col(0).transpose();
      I.noalias() += (Ic[1] * R.col(1)) * R.col(1).transpose();
      I.noalias() += (Ic[2] * R.col(2)) * R.col(2).transpose();
    } else {
      const Eigen::Matrix3d RI = R * to_eigen(Ic);
      I.noalias() = RI * R.transpose();
    }
    // Parallel axis theorem: I_B = I_C + m (|c|^2 1 - c c^T) = I_C + (h.c) 1 - h c^T.
    if constexpr (m != 0.0) {
      const Eigen::Vector3d& h = ws.h_B[b];
      const Eigen::Vector3d c = h / m;
      I.noalias() -= h * c.transpose();
      I.diagonal().array() += h.dot(c);
    }
    ws.I_B[b] = I;
  });
  ws.inertias_valid = true;
}

// Subtree spatial inertias (needs nothing else; updates what it depends on).
template <class Model>
inline void update_subtree_inertias(Workspace<Model>& ws) noexcept {
  if (ws.subtree_inertias_valid) return;
  update_body_inertias(ws);
  static_for<0, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    ws.I_B_subtree[b] = ws.I_B[b];
  });
  static_for_reverse<1, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    constexpr int p = Model::parent[b];
    ws.I_B_subtree[p] += ws.I_B_subtree[b];
  });
  ws.subtree_inertias_valid = true;
}

}  // namespace ergolift::rbd::detail
