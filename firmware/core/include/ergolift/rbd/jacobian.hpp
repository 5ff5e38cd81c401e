#pragma once
// Frame Jacobian J_IF, mixed representation: J_IF * nu = [velocity of the frame origin;
// angular velocity of the frame], inertial coordinates. Only the base columns and the
// columns of the joints between the base and the frame's body are nonzero.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "ergolift/contract/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::rbd {

// Jacobian of the body-fixed point p_IP (inertial coordinates) of body `body`: J * nu =
// [velocity of that point; angular velocity of the body].
template <class Model>
[[gnu::flatten]] inline void point_jacobian(const Workspace<Model>& ws, int body, const Eigen::Vector3d& p_IP,
                           FrameJacobian<Model>& J_IP) noexcept {
  constexpr int o = detail::base_dofs<Model>;
  J_IP.setZero();
  const Eigen::Vector3d r = p_IP - ws.p_IB[0];  // point relative to the base origin
  if constexpr (Model::n_bodies > 1) {
    for (int b = body; b > 0; b = Model::parent[b]) {
      const int col = o + b - 1;
      const Eigen::Vector3d& w = ws.S_omega[b];
      J_IP.template block<3, 1>(0, col) = ws.S_v[b] + w.cross(r);
      J_IP.template block<3, 1>(3, col) = w;
    }
  } else {
    static_cast<void>(body);
  }
  if constexpr (Model::floating_base) {
    J_IP.template block<3, 3>(0, 0).setIdentity();
    // v_P = v_B + omega x r = v_B - skew(r) omega
    J_IP.template block<3, 3>(0, 3) << 0.0, r.z(), -r.y(), -r.z(), 0.0, r.x(), r.y(), -r.x(), 0.0;
    J_IP.template block<3, 3>(3, 3).setIdentity();
  }
}

template <class Model>
[[gnu::flatten]] inline void frame_jacobian(const Workspace<Model>& ws, int frame, FrameJacobian<Model>& J_IF) noexcept {
  const int b = Model::frame_body[frame];
  const Eigen::Vector3d p_IF = ws.p_IB[b] + ws.R_IB[b] * detail::to_eigen(Model::p_BF[frame]);
  point_jacobian(ws, b, p_IF, J_IF);
}

}  // namespace ergolift::rbd
