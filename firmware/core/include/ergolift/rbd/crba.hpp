#pragma once
// Mass matrix by the composite-rigid-body algorithm, mixed representation.
//
// With all spatial quantities at the base origin in inertial axes (types.hpp), the base
// motion subspace of the mixed velocity is the identity, so
//   M_base,base = subtree inertia of body 0,  M_base,j = momentum of subtree j for s_dot_j = 1,
//   M_i,j = S_i^T (momentum of subtree j for s_dot_j = 1)  for i an ancestor of j (or i == j),
// and every other entry is zero. Only ancestor pairs are visited.
#include <Eigen/Core>

#include "ergolift/rbd/body_inertias.hpp"
#include "ergolift/contract/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::rbd {
namespace detail {

// Momentum [linear; angular about B] of subtree j moving with the unit motion of joint j.
// S_omega is zero for a prismatic joint, so one formula serves both joint types.
template <class Model>
inline void subtree_unit_momentum(const Workspace<Model>& ws, int j, Eigen::Vector3d& linear,
                                  Eigen::Vector3d& angular) noexcept {
  // Written out by component: GCC's vectorised form of the cross products stores halves of
  // a register pair to the stack and reloads it whole, a store-forwarding stall per joint.
  const double m = ws.m_subtree[j];
  const Eigen::Vector3d& h = ws.h_B_subtree[j];
  const Eigen::Vector3d& v = ws.S_v[j];
  const Eigen::Vector3d& w = ws.S_omega[j];
  const Eigen::Matrix3d& I = ws.I_B_subtree[j];
  linear.x() = m * v.x() + w.y() * h.z() - w.z() * h.y();
  linear.y() = m * v.y() + w.z() * h.x() - w.x() * h.z();
  linear.z() = m * v.z() + w.x() * h.y() - w.y() * h.x();
  angular.x() = I(0, 0) * w.x() + I(0, 1) * w.y() + I(0, 2) * w.z() + h.y() * v.z() - h.z() * v.y();
  angular.y() = I(1, 0) * w.x() + I(1, 1) * w.y() + I(1, 2) * w.z() + h.z() * v.x() - h.x() * v.z();
  angular.z() = I(2, 0) * w.x() + I(2, 1) * w.y() + I(2, 2) * w.z() + h.x() * v.y() - h.y() * v.x();
}

// S_i^T [angular; linear] for the motion subspace of joint i.
template <class Model>
inline double project_on_joint(const Workspace<Model>& ws, int i, const Eigen::Vector3d& linear,
                               const Eigen::Vector3d& angular) noexcept {
  return ws.S_omega[i].dot(angular) + ws.S_v[i].dot(linear);
}

}  // namespace detail

// Fills the full symmetric mass matrix M (nv x nv) for the configuration of the last
// forward_kinematics() on ws.
//
// The loops over bodies and ancestors run at run time: unrolled at compile time, the
// algorithm's code outgrows the instruction cache for a human-sized tree (tens of KiB)
// and fetching it costs more than the loop control it saves.
template <class Model>
[[gnu::flatten]] inline void mass_matrix(Workspace<Model>& ws, MassMatrix<Model>& M) noexcept {
  constexpr int o = detail::base_dofs<Model>;
  detail::update_subtree_inertias(ws);
  M.setZero();
  for (int j = Model::n_bodies - 1; j >= 1; --j) {
    const int col = o + j - 1;
    Eigen::Vector3d linear, angular;
    detail::subtree_unit_momentum(ws, j, linear, angular);
    M(col, col) = detail::project_on_joint(ws, j, linear, angular);
    for (int i = Model::parent[j]; i > 0; i = Model::parent[i]) {
      const int row = o + i - 1;
      const double Mij = detail::project_on_joint(ws, i, linear, angular);
      M(row, col) = Mij;
      M(col, row) = Mij;
    }
    if constexpr (Model::floating_base) {
      M.template block<3, 1>(0, col) = linear;
      M.template block<3, 1>(3, col) = angular;
      M.template block<1, 3>(col, 0) = linear.transpose();
      M.template block<1, 3>(col, 3) = angular.transpose();
    }
  }
  if constexpr (Model::floating_base) {
    const double m = ws.m_subtree[0];
    const Eigen::Vector3d& h = ws.h_B_subtree[0];
    // [f; n_B] = [m 1, -skew(h); skew(h), I_B] [v_B; omega]
    M.template topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
    Eigen::Matrix3d Sh;
    Sh << 0.0, -h.z(), h.y(), h.z(), 0.0, -h.x(), -h.y(), h.x(), 0.0;
    M.template block<3, 3>(0, 3) = -Sh;
    M.template block<3, 3>(3, 0) = Sh;
    M.template block<3, 3>(3, 3) = ws.I_B_subtree[0];
  }
}

}  // namespace ergolift::rbd
