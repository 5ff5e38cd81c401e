#pragma once
// Centroidal momentum, mixed representation: h_G = A_G(q) nu = [m * v_G; angular momentum
// about the centre of mass G], inertial axes.
//
// The momentum about the base origin B is the base block row of the mass matrix (crba.hpp):
// column j is the momentum of subtree j for s_dot_j = 1, the base columns are the subtree
// inertia of body 0. Moving the moment from B to G: L_G = L_B - (p_G - p_B) x p.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "ergolift/rbd/body_inertias.hpp"
#include "ergolift/rbd/crba.hpp"
#include "ergolift/contract/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"
#include "ergolift/rbd/velocity_kinematics.hpp"

namespace ergolift::rbd {

template <class Model>
[[gnu::flatten]] inline void centroidal_momentum_matrix(Workspace<Model>& ws, CentroidalMatrix<Model>& A_G) noexcept {
  detail::update_subtree_inertias(ws);
  const double m = ws.m_subtree[0];
  const Eigen::Vector3d& h = ws.h_B_subtree[0];
  const Eigen::Vector3d c = h / m;  // p_G - p_B
  // A fixed agent without joints (nv = 0, a participant that only stands there) has no
  // column at all, and a 3 × 1 block of a 6 × 0 matrix does not compile.
  if constexpr (Model::nv > 0)
    for (int j = 1; j < Model::n_bodies; ++j) {
      const int col = detail::joint_velocity_index<Model>(j);
      Eigen::Vector3d linear, angular;
      detail::subtree_unit_momentum(ws, j, linear, angular);
      A_G.template block<3, 1>(0, col) = linear;
      A_G.template block<3, 1>(3, col) = angular - c.cross(linear);
    }
  if constexpr (Model::floating_base) {
    // Base columns: [m 1, -skew(h); skew(h) - skew(c) m, I_B + skew(c) skew(h)].
    Eigen::Matrix3d Sc;
    Sc << 0.0, -c.z(), c.y(), c.z(), 0.0, -c.x(), -c.y(), c.x(), 0.0;
    const Eigen::Matrix3d Sh = m * Sc;  // skew(h) with h = m c
    A_G.template block<3, 3>(0, 0) = m * Eigen::Matrix3d::Identity();
    A_G.template block<3, 3>(0, 3) = -Sh;
    A_G.template block<3, 3>(3, 0).setZero();  // skew(h) - m skew(c) = 0
    // I_B - m (|c|^2 1 - c c^T): the rotational inertia about G.
    Eigen::Matrix3d I_G = ws.I_B_subtree[0] + h * c.transpose();
    I_G.diagonal().array() -= h.dot(c);
    A_G.template block<3, 3>(3, 3) = I_G;
  }
}

template <class Model>
[[gnu::flatten]] inline Vector6 centroidal_momentum(Workspace<Model>& ws, const Velocity<Model>& nu) noexcept {
  detail::update_body_inertias(ws);
  detail::body_velocities(ws, nu);
  Eigen::Vector3d linear = Eigen::Vector3d::Zero(), angular = Eigen::Vector3d::Zero();
  for (int b = 0; b < Model::n_bodies; ++b) {
    const double m = Model::mass[b];
    const Eigen::Vector3d& w = ws.omega[b];
    const Eigen::Vector3d& v = ws.v_B[b];
    const Eigen::Vector3d& hb = ws.h_B[b];
    linear += m * v + w.cross(hb);
    angular += ws.I_B[b] * w + hb.cross(v);
  }
  const Eigen::Vector3d c = ws.h_B_subtree[0] / ws.m_subtree[0];
  Vector6 h_G;
  h_G.template head<3>() = linear;
  h_G.template tail<3>() = angular - c.cross(linear);
  return h_G;
}

}  // namespace ergolift::rbd
