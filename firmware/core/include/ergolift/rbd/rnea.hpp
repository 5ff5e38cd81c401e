#pragma once
// Bias forces h(q, nu) (Coriolis, centrifugal and gravity) by the recursive Newton-Euler
// algorithm, mixed representation: M(q) nu_dot + h(q, nu) = B tau + J^T f.
//
// The recursion runs in the inertial frame placed at the current base origin (types.hpp).
// There the spatial acceleration of the base is [omega_dot; v_dot_B - omega x v_B], so with
// nu_dot = 0 and gravity entering as an upward acceleration of the base,
//   alpha_0 = 0,  a_0 = -omega x v_B - g.
// The base rows of h are [f; n_B], the force and moment about the base origin.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "ergolift/rbd/body_inertias.hpp"
#include "ergolift/contract/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"
#include "ergolift/rbd/velocity_kinematics.hpp"

namespace ergolift::rbd {
template <class Model>
[[gnu::flatten]] inline void bias_forces(Workspace<Model>& ws, const Velocity<Model>& nu, Velocity<Model>& h) noexcept {
  detail::update_body_inertias(ws);
  const Eigen::Vector3d g = detail::to_eigen(Model::gravity);

  detail::base_twist<Model>(nu, ws.omega[0], ws.v_B[0]);
  ws.alpha[0].setZero();
  ws.a_B[0] = -ws.omega[0].cross(ws.v_B[0]) - g;

  // Forward: twists and velocity-product accelerations; body forces.
  detail::static_for<0, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    if constexpr (b > 0) {
      constexpr int p = Model::parent[b];
      const double s_dot = nu[detail::joint_velocity_index<Model>(b)];
      const Eigen::Vector3d v_J = s_dot * ws.S_v[b];
      if constexpr (Model::joint_type[b] == JointType::revolute) {
        const Eigen::Vector3d omega_J = s_dot * ws.S_omega[b];
        ws.omega[b] = ws.omega[p] + omega_J;
        ws.v_B[b] = ws.v_B[p] + v_J;
        ws.alpha[b] = ws.alpha[p] + ws.omega[b].cross(omega_J);
        ws.a_B[b] = ws.a_B[p] + ws.omega[b].cross(v_J) + ws.v_B[b].cross(omega_J);
      } else {
        ws.omega[b] = ws.omega[p];
        ws.v_B[b] = ws.v_B[p] + v_J;
        ws.alpha[b] = ws.alpha[p];
        ws.a_B[b] = ws.a_B[p] + ws.omega[b].cross(v_J);
      }
    }
    if constexpr (detail::massless<Model>[b]) {
      ws.f[b].setZero();
      ws.n_B[b].setZero();
    } else {
      constexpr double m = Model::mass[b];
      const Eigen::Vector3d& w = ws.omega[b];
      const Eigen::Vector3d& v = ws.v_B[b];
      const Eigen::Vector3d& hb = ws.h_B[b];
      const Eigen::Matrix3d& I = ws.I_B[b];
      const Eigen::Vector3d linear = m * v + w.cross(hb);       // momentum
      const Eigen::Vector3d angular = I * w + hb.cross(v);
      // f = I a + v x* (I v)
      ws.f[b] = m * ws.a_B[b] + ws.alpha[b].cross(hb) + w.cross(linear);
      ws.n_B[b] = I * ws.alpha[b] + hb.cross(ws.a_B[b]) + w.cross(angular) + v.cross(linear);
    }
  });

  // Backward: project on the joints and accumulate into the parents.
  detail::static_for_reverse<1, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    constexpr int p = Model::parent[b];
    if constexpr (Model::joint_type[b] == JointType::revolute) {
      h[detail::joint_velocity_index<Model>(b)] = ws.S_omega[b].dot(ws.n_B[b]) + ws.S_v[b].dot(ws.f[b]);
    } else {
      h[detail::joint_velocity_index<Model>(b)] = ws.S_v[b].dot(ws.f[b]);
    }
    ws.f[p] += ws.f[b];
    ws.n_B[p] += ws.n_B[b];
  });
  if constexpr (Model::floating_base) {
    h.template head<3>() = ws.f[0];
    h.template segment<3>(3) = ws.n_B[0];
  }
}

// Generalized gravity forces g(q) = h(q, 0), from subtree masses and centres of mass only.
template <class Model>
[[gnu::flatten]] inline void gravity_torques(Workspace<Model>& ws, Velocity<Model>& g_q) noexcept {
  detail::update_subtree_mass(ws);
  const Eigen::Vector3d g = detail::to_eigen(Model::gravity);
  detail::static_for<1, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    // Force and moment about B that hold subtree b against gravity.
    const Eigen::Vector3d f = -ws.m_subtree[b] * g;
    if constexpr (Model::joint_type[b] == JointType::revolute) {
      const Eigen::Vector3d n_B = -ws.h_B_subtree[b].cross(g);
      g_q[detail::joint_velocity_index<Model>(b)] = ws.S_omega[b].dot(n_B) + ws.S_v[b].dot(f);
    } else {
      g_q[detail::joint_velocity_index<Model>(b)] = ws.S_v[b].dot(f);
    }
  });
  if constexpr (Model::floating_base) {
    g_q.template head<3>() = -ws.m_subtree[0] * g;
    g_q.template segment<3>(3) = -ws.h_B_subtree[0].cross(g);
  }
}

}  // namespace ergolift::rbd
