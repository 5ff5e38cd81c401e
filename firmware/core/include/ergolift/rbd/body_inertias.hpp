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
#include <array>

#include <Eigen/Core>

#include "ergolift/contract/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::rbd::detail {

// Bodies without mass and without rotational inertia: split joints leave such links
// between their axes, and they contribute nothing to any inertia.
template <class Model>
inline constexpr std::array<bool, Model::n_bodies> massless = [] {
  std::array<bool, Model::n_bodies> out{};
  for (int b = 0; b < Model::n_bodies; ++b) out[b] = Model::mass[b] == 0.0 && Model::I_C[b] == Sym3{};
  return out;
}();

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
      if constexpr (!is_zero(Model::p_BC[b])) c += times_constant<Model::p_BC[b]>(ws.R_IB[b]);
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
    // Rotate the inertia about the centre of mass to inertial axes, I = R * I_C * R^T,
    // computing the six distinct entries only: I_ij = row_i(R I_C) . row_j(R).
    Eigen::Matrix3d A;  // R * I_C
    if constexpr (is_diagonal(Ic)) {
      A.col(0) = Ic[0] * R.col(0);
      A.col(1) = Ic[1] * R.col(1);
      A.col(2) = Ic[2] * R.col(2);
    } else {
      A.noalias() = R * to_eigen(Ic);
    }
    double xx = A.row(0).dot(R.row(0)), yy = A.row(1).dot(R.row(1)), zz = A.row(2).dot(R.row(2));
    double xy = A.row(0).dot(R.row(1)), xz = A.row(0).dot(R.row(2)), yz = A.row(1).dot(R.row(2));
    // Parallel axis theorem: I_B = I_C + m (|c|^2 1 - c c^T) with h = m c.
    if constexpr (m != 0.0) {
      const Eigen::Vector3d& h = ws.h_B[b];
      const Eigen::Vector3d c = h * (1.0 / m);
      xx += h.y() * c.y() + h.z() * c.z();
      yy += h.x() * c.x() + h.z() * c.z();
      zz += h.x() * c.x() + h.y() * c.y();
      xy -= h.x() * c.y();
      xz -= h.x() * c.z();
      yz -= h.y() * c.z();
    }
    Eigen::Matrix3d& I = ws.I_B[b];
    I(0, 0) = xx; I(1, 1) = yy; I(2, 2) = zz;
    I(0, 1) = I(1, 0) = xy;
    I(0, 2) = I(2, 0) = xz;
    I(1, 2) = I(2, 1) = yz;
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
