#pragma once
// One agent's share of the coupled dynamics at the current state: its mass matrix (and
// its Cholesky factor on the tree's pattern, rbd/tree_cholesky.hpp), bias forces, and the stacked Jacobians and J-dot-nu of the frames
// it touches the world or the object with. Computed with the generated kernels.
#include <array>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "ergolift/control/coupled_sizes.hpp"
#include "ergolift/rbd/algorithms.hpp"
#include "ergolift/rbd/tree_cholesky.hpp"

namespace ergolift::control {

template <class Model, int NContacts>
struct AgentDynamics {
  static constexpr int nv = Model::nv;
  static constexpr int nj = Model::n_joints;
  static constexpr int nk = 6 * NContacts;

  rbd::Workspace<Model> ws;
  rbd::MassMatrix<Model> M;
  rbd::TreeCholesky<Model> M_factor;
  rbd::Velocity<Model> h;
  Eigen::Matrix<double, nk, nv> J;           // contact frames, stacked
  Eigen::Matrix<double, nk, 1> Jdot_nu;
  // M⁻¹ Jᵀ, row-major: the tree solves work on rows, each a vector of nk.
  Eigen::Matrix<double, nv, nk, Eigen::RowMajor> Minv_JT;
  Eigen::Matrix<double, nv, 1> Minv_h;       // M⁻¹ h
  std::array<Eigen::Isometry3d, NContacts> X_IC;  // contact frame poses
  rbd::FrameJacobian<Model> J_frame;          // scratch

  // Evaluates every quantity at (q, nu) for the given contact frames. Returns false when the
  // mass matrix is not positive definite (a corrupt state).
  bool update(const rbd::Configuration<Model>& q, const rbd::Velocity<Model>& nu,
              const std::array<int, NContacts>& frames) noexcept {
    rbd::forward_kinematics<Model>(q, ws);
    rbd::mass_matrix<Model>(ws, M);
    rbd::bias_forces<Model>(ws, nu, h);
    for (int k = 0; k < NContacts; ++k) {
      X_IC[k] = rbd::frame_pose<Model>(ws, frames[k]);
      rbd::frame_jacobian<Model>(ws, frames[k], J_frame);
      J.template middleRows<6>(6 * k) = J_frame;
      Jdot_nu.template segment<6>(6 * k) = rbd::frame_jdot_nu<Model>(ws, nu, frames[k]);
    }
    if (!M_factor.compute(M)) return false;
    Minv_JT = J.transpose();
    M_factor.solve_in_place(Minv_JT);
    Minv_h = h;
    M_factor.solve_in_place(Minv_h);
    return true;
  }
};

}  // namespace ergolift::control

namespace ergolift::control {

// The object's dynamics and, for every contact of the scenario, the Jacobian and J-dot-nu
// of the handle it grasps (zero for feet, which touch the ground).
template <class Model, int NContacts>
struct ObjectDynamics {
  static_assert(Model::nv == 6, "the object is one free rigid body");
  rbd::Workspace<Model> ws;
  rbd::MassMatrix<Model> M;
  Eigen::LLT<rbd::MassMatrix<Model>> M_llt;
  rbd::Velocity<Model> h;
  std::array<Eigen::Matrix<double, 6, 6>, NContacts> J_handle;
  std::array<Vector6d, NContacts> Jdot_nu_handle;
  std::array<Eigen::Isometry3d, NContacts> X_IH;
  rbd::FrameJacobian<Model> J_frame;
  Eigen::Vector3d p_IG;  // centre of mass

  bool update(const rbd::Configuration<Model>& q, const rbd::Velocity<Model>& nu,
              const std::array<int, NContacts>& handle_frames) noexcept {
    rbd::forward_kinematics<Model>(q, ws);
    rbd::mass_matrix<Model>(ws, M);
    rbd::bias_forces<Model>(ws, nu, h);
    p_IG = rbd::center_of_mass<Model>(ws);
    for (int i = 0; i < NContacts; ++i) {
      if (handle_frames[i] < 0) {
        J_handle[i].setZero();
        Jdot_nu_handle[i].setZero();
        X_IH[i].setIdentity();
        continue;
      }
      X_IH[i] = rbd::frame_pose<Model>(ws, handle_frames[i]);
      rbd::frame_jacobian<Model>(ws, handle_frames[i], J_frame);
      J_handle[i] = J_frame;
      Jdot_nu_handle[i] = rbd::frame_jdot_nu<Model>(ws, nu, handle_frames[i]);
    }
    M_llt.compute(M);
    return M_llt.info() == Eigen::Success;
  }
};

}  // namespace ergolift::control
