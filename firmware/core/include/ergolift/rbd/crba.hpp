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
#include "ergolift/rbd/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::rbd {
namespace detail {

// Momentum [linear; angular about B] of subtree j moving with the unit motion of joint j.
template <class Model, int j>
inline void subtree_unit_momentum(const Workspace<Model>& ws, Eigen::Vector3d& linear,
                                  Eigen::Vector3d& angular) noexcept {
  const double m = ws.m_subtree[j];
  const Eigen::Vector3d& h = ws.h_B_subtree[j];
  const Eigen::Vector3d& v = ws.S_v[j];
  if constexpr (Model::joint_type[j] == JointType::revolute) {
    const Eigen::Vector3d& w = ws.S_omega[j];
    linear = m * v + w.cross(h);
    angular = ws.I_B_subtree[j] * w + h.cross(v);
  } else {
    linear = m * v;
    angular = h.cross(v);
  }
}

// S_i^T [angular; linear] for the motion subspace of joint i.
template <class Model, int i>
inline double project_on_joint(const Workspace<Model>& ws, const Eigen::Vector3d& linear,
                               const Eigen::Vector3d& angular) noexcept {
  if constexpr (Model::joint_type[i] == JointType::revolute) {
    return ws.S_omega[i].dot(angular) + ws.S_v[i].dot(linear);
  } else {
    return ws.S_v[i].dot(linear);
  }
}

}  // namespace detail

// Fills the full symmetric mass matrix M (nv x nv) for the configuration of the last
// forward_kinematics() on ws.
template <class Model>
[[gnu::flatten]] inline void mass_matrix(Workspace<Model>& ws, MassMatrix<Model>& M) noexcept {
  constexpr int o = detail::base_dofs<Model>;
  detail::update_subtree_inertias(ws);
  M.setZero();
  detail::static_for_reverse<1, Model::n_bodies>([&](auto body) {
    constexpr int j = decltype(body)::value;
    constexpr int col = o + j - 1;
    Eigen::Vector3d linear, angular;
    detail::subtree_unit_momentum<Model, j>(ws, linear, angular);
    M(col, col) = detail::project_on_joint<Model, j>(ws, linear, angular);
    detail::static_for_chain<Model, Model::parent[j]>([&](auto ancestor) {
      constexpr int i = decltype(ancestor)::value;
      constexpr int row = o + i - 1;
      const double Mij = detail::project_on_joint<Model, i>(ws, linear, angular);
      M(row, col) = Mij;
      M(col, row) = Mij;
    });
    if constexpr (Model::floating_base) {
      M.template block<3, 1>(0, col) = linear;
      M.template block<3, 1>(3, col) = angular;
      M.template block<1, 3>(col, 0) = linear.transpose();
      M.template block<1, 3>(col, 3) = angular.transpose();
    }
  });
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
