#pragma once
// Body twists for a mixed velocity nu, at the base origin in inertial axes (types.hpp):
// ws.omega[b] and ws.v_B[b] (velocity of the point of body b that is at B).
#include <Eigen/Core>

#include "ergolift/contract/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::rbd::detail {

template <class Model>
inline void base_twist(const Velocity<Model>& nu, Eigen::Vector3d& omega, Eigen::Vector3d& v_B) noexcept {
  if constexpr (Model::floating_base) {
    v_B = nu.template head<3>();
    omega = nu.template segment<3>(3);
  } else {
    v_B.setZero();
    omega.setZero();
  }
}

// Joint twist S_b * s_dot_b.
template <class Model, int b>
inline void joint_twist(const Workspace<Model>& ws, double s_dot, Eigen::Vector3d& omega_J,
                        Eigen::Vector3d& v_J) noexcept {
  if constexpr (Model::joint_type[b] == JointType::revolute) omega_J = s_dot * ws.S_omega[b];
  else omega_J.setZero();
  v_J = s_dot * ws.S_v[b];
}

template <class Model>
inline void body_velocities(Workspace<Model>& ws, const Velocity<Model>& nu) noexcept {
  base_twist<Model>(nu, ws.omega[0], ws.v_B[0]);
  static_for<1, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    constexpr int p = Model::parent[b];
    const double s_dot = nu[joint_velocity_index<Model>(b)];
    if constexpr (Model::joint_type[b] == JointType::revolute) {
      ws.omega[b] = ws.omega[p] + s_dot * ws.S_omega[b];
    } else {
      ws.omega[b] = ws.omega[p];
    }
    ws.v_B[b] = ws.v_B[p] + s_dot * ws.S_v[b];
  });
}

}  // namespace ergolift::rbd::detail
