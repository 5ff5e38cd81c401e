#pragma once
// J_dot(q, nu) * nu of a frame, mixed representation: the classical acceleration of the
// frame origin and the angular acceleration of the frame when nu_dot = 0, inertial
// coordinates. Only the joints between the base and the frame's body are visited.
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "ergolift/contract/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"
#include "ergolift/rbd/velocity_kinematics.hpp"

namespace ergolift::rbd {

// Same for the body-fixed point p_IP (inertial coordinates) of body `body`.
template <class Model>
[[gnu::flatten]] inline Vector6 point_jdot_nu(const Workspace<Model>& ws, const Velocity<Model>& nu, int body,
                             const Eigen::Vector3d& p_IP) noexcept {
  // Twist and velocity-product acceleration at the base origin (see rnea.hpp), no gravity.
  Eigen::Vector3d omega, v_B;
  detail::base_twist<Model>(nu, omega, v_B);
  Eigen::Vector3d alpha = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_B = -omega.cross(v_B);
  if constexpr (Model::n_bodies > 1) {
    // The chain from the body to the base, walked from the base outwards.
    std::array<int, Model::n_bodies> chain{};
    int depth = 0;
    for (int b = body; b > 0; b = Model::parent[b]) chain[depth++] = b;
    for (int k = depth - 1; k >= 0; --k) {
      const int b = chain[k];
      const double s_dot = nu[detail::joint_velocity_index<Model>(b)];
      const Eigen::Vector3d omega_J = s_dot * ws.S_omega[b];  // zero for prismatic joints
      const Eigen::Vector3d v_J = s_dot * ws.S_v[b];
      omega += omega_J;
      v_B += v_J;
      alpha += omega.cross(omega_J);
      a_B += omega.cross(v_J) + v_B.cross(omega_J);
    }
  } else {
    static_cast<void>(body);
  }
  // Classical acceleration of the point: a_B + alpha x r + omega x (v_B + omega x r).
  const Eigen::Vector3d r = p_IP - ws.p_IB[0];
  const Eigen::Vector3d v_P = v_B + omega.cross(r);
  Vector6 out;
  out.template head<3>() = a_B + alpha.cross(r) + omega.cross(v_P);
  out.template tail<3>() = alpha;
  return out;
}

template <class Model>
[[gnu::flatten]] inline Vector6 frame_jdot_nu(Workspace<Model>& ws, const Velocity<Model>& nu, int frame) noexcept {
  const int b = Model::frame_body[frame];
  const Eigen::Vector3d p_IF = ws.p_IB[b] + ws.R_IB[b] * detail::to_eigen(Model::p_BF[frame]);
  return point_jdot_nu(ws, nu, b, p_IF);
}

}  // namespace ergolift::rbd
