#pragma once
// Configuration, velocity and result types of the rigid-body algorithms, and the workspace
// that holds every per-body intermediate. All sizes come from the model at compile time;
// nothing here allocates.
//
// Reference point and axes. Inside the workspace, spatial quantities of all bodies are
// expressed at one point, the base origin B (p_IB[0]), with the axes of the inertial frame I
// ("_B" suffix below). Since these are the point and axes of the mixed base velocity, the
// base motion subspace is the identity, and spatial vectors of different bodies add without
// transforms. Ordering inside the workspace is split into named 3-vectors:
//   motion:  omega (angular), v_B (velocity of the body-fixed point at B)
//   force:   n_B (moment about B), f (force)
#include <array>

#include <Eigen/Core>

#include "ergolift/contract/model.hpp"

namespace ergolift::rbd {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// Base pose (ignored for motion but used for placement on a fixed-base model) and joint
// positions s (rad or m), s[b - 1] for the joint that moves body b.
template <class Model>
struct Configuration {
  Eigen::Vector3d p_IB = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_IB = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, Model::n_joints, 1> s = Eigen::Matrix<double, Model::n_joints, 1>::Zero();
};

// Mixed velocity nu = [v_IB; omega_IB; s_dot] (floating base) or s_dot (fixed base).
template <class Model>
using Velocity = Eigen::Matrix<double, Model::nv, 1>;

template <class Model>
using MassMatrix = Eigen::Matrix<double, Model::nv, Model::nv>;

// Maps nu to [velocity of the frame origin; angular velocity], inertial coordinates.
template <class Model>
using FrameJacobian = Eigen::Matrix<double, 6, Model::nv>;

// Maps nu to [linear momentum; angular momentum about the centre of mass], inertial axes.
template <class Model>
using CentroidalMatrix = Eigen::Matrix<double, 6, Model::nv>;

template <class Model>
struct Workspace {
  static constexpr int n_bodies = Model::n_bodies;
  template <class T>
  using PerBody = std::array<T, n_bodies>;

  // Written by forward_kinematics().
  PerBody<Eigen::Matrix3d> R_IB;       // orientation of each body
  PerBody<Eigen::Vector3d> p_IB;       // origin of each body
  PerBody<Eigen::Vector3d> p_BBb;      // p_IB[b] - p_IB[0]: body origin relative to the base origin
  PerBody<Eigen::Vector3d> S_omega;    // motion subspace of joint b at B: angular part
  PerBody<Eigen::Vector3d> S_v;        //                                    linear part

  // Body inertia at B, inertial axes: first moment m * (p_C - p_B) and rotational inertia
  // about B (the mass is Model::mass[b]). Filled on demand by the dynamics algorithms.
  PerBody<Eigen::Vector3d> h_B;
  PerBody<Eigen::Matrix3d> I_B;
  // Composite (subtree) inertia at B.
  PerBody<double> m_subtree;
  PerBody<Eigen::Vector3d> h_B_subtree;
  PerBody<Eigen::Matrix3d> I_B_subtree;

  // Velocity-pass scratch: body twist, bias acceleration and force, all at B.
  PerBody<Eigen::Vector3d> omega, v_B, alpha, a_B, n_B, f;

  // Validity of the on-demand quantities; forward_kinematics() clears them.
  bool inertias_valid = false;
  bool subtree_inertias_valid = false;
  bool subtree_mass_valid = false;

  // Everything starts at zero (identity orientations), so nothing is ever read uninitialised.
  Workspace() noexcept {
    for (int b = 0; b < n_bodies; ++b) {
      R_IB[b].setIdentity();
      for (auto* v : {&p_IB[b], &p_BBb[b], &S_omega[b], &S_v[b], &h_B[b], &h_B_subtree[b], &omega[b], &v_B[b],
                      &alpha[b], &a_B[b], &n_B[b], &f[b]}) {
        v->setZero();
      }
      I_B[b].setZero();
      I_B_subtree[b].setZero();
      m_subtree[b] = 0.0;
    }
  }
};

}  // namespace ergolift::rbd
