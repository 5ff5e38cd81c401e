#pragma once
// Checks of the rigid-body algorithms (ergolift/rbd) that work on any model, for tests.
//
// Every reference value here is computed from body poses only, by finite differences along
// paths of constant mixed velocity, q(t) = integrate(q, nu, t): p_IB += t v_IB,
// R_IB = exp(t omega_IB) R_IB, s += t s_dot. Along such a path nu_dot = 0 exactly, so
//   velocities of points = first differences, accelerations = second differences,
//   Jacobian column k = first difference along the unit velocity e_k,
//   M = sum over bodies of J_C^T m J_C + J_omega^T I J_omega,
//   h = sum over bodies of J_C^T m (a_C - g) + J_omega^T (I omega_dot + omega x I omega)
// (virtual power), g = gradient of the potential energy. Each function returns the largest
// absolute difference between the algorithm and its reference; compare it against a
// tolerance scaled to the model (masses, lengths). These run on the host and may allocate.
#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "ergolift/rbd/algorithms.hpp"
#include "ergolift/rbd/tree_cholesky.hpp"
#include "ergolift/spatial/axis_angle.hpp"
#include "ergolift/spatial/rotation_log.hpp"
#include "ergolift/spatial/skew.hpp"

namespace ergolift::testing {

using rbd::Configuration;
using rbd::Velocity;
using rbd::Workspace;

template <class Model>
using DynamicJacobian = Eigen::Matrix<double, 6, Model::nv>;

// ---------------------------------------------------------------- configurations, paths

template <class Model>
Configuration<Model> random_configuration(std::mt19937& rng, double joint_range = 1.5) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Configuration<Model> q;
  q.p_IB = Eigen::Vector3d(u(rng), u(rng), u(rng));
  q.R_IB = spatial::rotation_exp(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 1.5);
  for (int i = 0; i < Model::n_joints; ++i) q.s[i] = joint_range * u(rng);
  return q;
}

template <class Model>
Velocity<Model> random_velocity(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Velocity<Model> nu;
  for (int i = 0; i < Model::nv; ++i) nu[i] = scale * u(rng);
  return nu;
}

// Configuration reached after time t at constant mixed velocity nu (a fixed base stays put).
template <class Model>
Configuration<Model> integrate(const Configuration<Model>& q, const Velocity<Model>& nu, double t) {
  Configuration<Model> out = q;
  constexpr int o = Model::floating_base ? 6 : 0;
  if constexpr (Model::floating_base) {
    out.p_IB += t * nu.template head<3>();
    out.R_IB = spatial::rotation_exp(t * nu.template segment<3>(3)) * q.R_IB;
  }
  for (int i = 0; i < Model::n_joints; ++i) out.s[i] += t * nu[o + i];
  return out;
}

template <class Model>
Velocity<Model> unit_velocity(int k) {
  Velocity<Model> e = Velocity<Model>::Zero();
  e[k] = 1.0;
  return e;
}

// ---------------------------------------------------------------- independent kinematics

// Body poses by composing homogeneous transforms joint by joint (no shared code with
// rbd::forward_kinematics beyond the model data).
template <class Model>
Eigen::Isometry3d reference_body_pose(const Configuration<Model>& q, int body) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if constexpr (Model::n_bodies > 1) {
    if (body > 0) {
      const int b = body;
      Eigen::Isometry3d T_PB0 = Eigen::Isometry3d::Identity();
      T_PB0.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(Model::R_PB0[b].data());
      T_PB0.translation() = Eigen::Map<const Eigen::Vector3d>(Model::p_PB0[b].data());
      const Eigen::Vector3d axis = Eigen::Map<const Eigen::Vector3d>(Model::joint_axis[b].data());
      Eigen::Isometry3d T_J = Eigen::Isometry3d::Identity();
      if (Model::joint_type[b] == rbd::JointType::revolute) {
        T_J.linear() = Eigen::AngleAxisd(q.s[b - 1], axis).toRotationMatrix();
      } else {
        T_J.translation() = q.s[b - 1] * axis;
      }
      return reference_body_pose(q, Model::parent[b]) * T_PB0 * T_J;
    }
  }
  static_cast<void>(body);
  T.linear() = q.R_IB;
  T.translation() = q.p_IB;
  return T;
}

// Largest difference between rbd::forward_kinematics and reference_body_pose over bodies.
template <class Model>
double forward_kinematics_error(const Configuration<Model>& q) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  double err = 0.0;
  for (int b = 0; b < Model::n_bodies; ++b) {
    const Eigen::Isometry3d T = reference_body_pose(q, b);
    err = std::max(err, (T.linear() - ws.R_IB[b]).cwiseAbs().maxCoeff());
    err = std::max(err, (T.translation() - ws.p_IB[b]).cwiseAbs().maxCoeff());
  }
  return err;
}

struct BodySample {
  Eigen::Vector3d p_IC;  // centre of mass
  Eigen::Matrix3d R_IB;
};

template <class Model>
BodySample body_sample(const Workspace<Model>& ws, int b) {
  const Eigen::Vector3d p_BC = Eigen::Map<const Eigen::Vector3d>(Model::p_BC[b].data());
  return {ws.p_IB[b] + ws.R_IB[b] * p_BC, ws.R_IB[b]};
}

template <class Model>
Eigen::Matrix3d body_inertia_world(const Workspace<Model>& ws, int b) {
  const auto& I = Model::I_C[b];
  Eigen::Matrix3d Ic;
  Ic << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  return ws.R_IB[b] * Ic * ws.R_IB[b].transpose();
}

// First and second time derivatives of body poses along q(t) = integrate(q, nu, t) at t = 0.
template <class Model>
struct BodyMotion {
  std::array<Eigen::Vector3d, Model::n_bodies> v_C, a_C, omega, omega_dot;
};

template <class Model>
BodyMotion<Model> body_motion_fd(const Configuration<Model>& q, const Velocity<Model>& nu, double eps) {
  Workspace<Model> w0, wp, wm;
  rbd::forward_kinematics(q, w0);
  rbd::forward_kinematics(integrate(q, nu, eps), wp);
  rbd::forward_kinematics(integrate(q, nu, -eps), wm);
  BodyMotion<Model> out;
  for (int b = 0; b < Model::n_bodies; ++b) {
    const BodySample s0 = body_sample(w0, b), sp = body_sample(wp, b), sm = body_sample(wm, b);
    out.v_C[b] = (sp.p_IC - sm.p_IC) / (2.0 * eps);
    out.a_C[b] = (sp.p_IC - 2.0 * s0.p_IC + sm.p_IC) / (eps * eps);
    const Eigen::Matrix3d R_dot = (sp.R_IB - sm.R_IB) / (2.0 * eps);
    const Eigen::Matrix3d R_ddot = (sp.R_IB - 2.0 * s0.R_IB + sm.R_IB) / (eps * eps);
    // skew(omega) = R_dot R^T; d/dt skew(omega) = R_ddot R^T + R_dot R_dot^T (symmetric part).
    out.omega[b] = spatial::vee(R_dot * s0.R_IB.transpose());
    out.omega_dot[b] = spatial::vee(R_ddot * s0.R_IB.transpose());
  }
  return out;
}

// ---------------------------------------------------------------- checks

// Frame Jacobian against differences of frame_pose (position; rotation by its logarithm).
template <class Model>
double frame_jacobian_error(const Configuration<Model>& q, int frame, double eps = 1e-6) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  rbd::FrameJacobian<Model> J;
  rbd::frame_jacobian(ws, frame, J);
  double err = 0.0;
  for (int k = 0; k < Model::nv; ++k) {
    Workspace<Model> wp, wm;
    rbd::forward_kinematics(integrate(q, unit_velocity<Model>(k), eps), wp);
    rbd::forward_kinematics(integrate(q, unit_velocity<Model>(k), -eps), wm);
    const Eigen::Isometry3d Tp = rbd::frame_pose(wp, frame), Tm = rbd::frame_pose(wm, frame);
    Eigen::Matrix<double, 6, 1> col;
    col.head<3>() = (Tp.translation() - Tm.translation()) / (2.0 * eps);
    col.tail<3>() = spatial::rotation_log(Tp.linear() * Tm.linear().transpose()) / (2.0 * eps);
    err = std::max(err, (col - J.col(k)).cwiseAbs().maxCoeff());
  }
  return err;
}

// J_dot nu against the difference of J(q(t)) nu along nu, and against the second
// difference of the frame position.
template <class Model>
double frame_jdot_nu_error(const Configuration<Model>& q, const Velocity<Model>& nu, int frame,
                           double eps = 1e-5) {
  Workspace<Model> ws, wp, wm;
  rbd::forward_kinematics(q, ws);
  const rbd::Vector6 a = rbd::frame_jdot_nu(ws, nu, frame);
  rbd::forward_kinematics(integrate(q, nu, eps), wp);
  rbd::forward_kinematics(integrate(q, nu, -eps), wm);
  rbd::FrameJacobian<Model> Jp, Jm;
  rbd::frame_jacobian(wp, frame, Jp);
  rbd::frame_jacobian(wm, frame, Jm);
  const rbd::Vector6 a_fd = (Jp * nu - Jm * nu) / (2.0 * eps);
  // Second difference of the position, with a step suited to second differences.
  const double e2 = 1e-4;
  Workspace<Model> wp2, wm2;
  rbd::forward_kinematics(integrate(q, nu, e2), wp2);
  rbd::forward_kinematics(integrate(q, nu, -e2), wm2);
  const Eigen::Vector3d a_lin_fd = (rbd::frame_position(wp2, frame) - 2.0 * rbd::frame_position(ws, frame) +
                                    rbd::frame_position(wm2, frame)) / (e2 * e2);
  double err = (a - a_fd).cwiseAbs().maxCoeff();
  err = std::max(err, (a.head<3>() - a_lin_fd).cwiseAbs().maxCoeff());
  return err;
}

// Point Jacobians of every body's centre of mass and angular velocity, by differences.
template <class Model>
void body_jacobians_fd(const Configuration<Model>& q, double eps,
                       std::array<DynamicJacobian<Model>, Model::n_bodies>& J) {
  for (int k = 0; k < Model::nv; ++k) {
    const BodyMotion<Model> m = body_motion_fd(q, unit_velocity<Model>(k), eps);
    for (int b = 0; b < Model::n_bodies; ++b) {
      J[b].template block<3, 1>(0, k) = m.v_C[b];
      J[b].template block<3, 1>(3, k) = m.omega[b];
    }
  }
}

// Mass matrix against sum_b J_b^T diag(m, I) J_b; also its symmetry.
template <class Model>
double mass_matrix_error(const Configuration<Model>& q, double eps = 1e-6) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  rbd::MassMatrix<Model> M;
  rbd::mass_matrix(ws, M);
  std::array<DynamicJacobian<Model>, Model::n_bodies> J;
  body_jacobians_fd(q, eps, J);
  rbd::MassMatrix<Model> M_ref = rbd::MassMatrix<Model>::Zero();
  for (int b = 0; b < Model::n_bodies; ++b) {
    const auto Jv = J[b].template topRows<3>();
    const auto Jw = J[b].template bottomRows<3>();
    M_ref += Model::mass[b] * Jv.transpose() * Jv + Jw.transpose() * body_inertia_world(ws, b) * Jw;
  }
  return std::max((M - M_ref).cwiseAbs().maxCoeff(), (M - M.transpose()).cwiseAbs().maxCoeff());
}

// Smallest eigenvalue of the mass matrix (positive definite: > 0).
template <class Model>
double mass_matrix_min_eigenvalue(const Configuration<Model>& q) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  rbd::MassMatrix<Model> M;
  rbd::mass_matrix(ws, M);
  Eigen::MatrixXd Md = M;
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Md, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

// The tree factorisation M = LᵀL (rbd/tree_cholesky.hpp) at q: the largest of ‖M − LᵀL‖,
// of the entries of L outside the tree's pattern (must stay exactly zero: no fill-in), and
// of the residual ‖M (M⁻¹X) − X‖ for the dense X = I, relative to ‖M‖. Also returns false
// in `factored` when the factorisation refused M.
template <class Model>
double tree_cholesky_error(const Configuration<Model>& q, bool& factored) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  rbd::MassMatrix<Model> M;
  rbd::mass_matrix(ws, M);
  rbd::TreeCholesky<Model> factor;
  factored = factor.compute(M);
  const auto& L = factor.factor();
  double off_pattern = 0.0;
  constexpr auto lambda = rbd::velocity_parents<Model>();
  for (int i = 0; i < Model::nv; ++i) {
    for (int j = 0; j < Model::nv; ++j) {
      bool on_pattern = j == i;
      for (int a = lambda[i]; a >= 0 && !on_pattern; a = lambda[a]) on_pattern = a == j;
      if (!on_pattern) off_pattern = std::max(off_pattern, std::abs(L(i, j)));
    }
  }
  Eigen::Matrix<double, Model::nv, Model::nv, Eigen::RowMajor> X =
      Eigen::Matrix<double, Model::nv, Model::nv, Eigen::RowMajor>::Identity();
  factor.solve_in_place(X);
  const rbd::MassMatrix<Model> residual = M * X - rbd::MassMatrix<Model>::Identity();
  const double scale = M.cwiseAbs().maxCoeff();
  return std::max({(M - L.transpose() * L).cwiseAbs().maxCoeff() / scale, off_pattern,
                   residual.cwiseAbs().maxCoeff()});
}

// Bias forces against virtual power of the Newton-Euler wrenches of every body along the
// constant-velocity path (eps: step of the second differences).
template <class Model>
double bias_forces_error(const Configuration<Model>& q, const Velocity<Model>& nu, double eps = 1e-4) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  Velocity<Model> h;
  rbd::bias_forces(ws, nu, h);
  std::array<DynamicJacobian<Model>, Model::n_bodies> J;
  body_jacobians_fd(q, 1e-6, J);
  const BodyMotion<Model> m = body_motion_fd(q, nu, eps);
  const Eigen::Vector3d g = Eigen::Map<const Eigen::Vector3d>(Model::gravity.data());
  Velocity<Model> h_ref = Velocity<Model>::Zero();
  for (int b = 0; b < Model::n_bodies; ++b) {
    const Eigen::Matrix3d I = body_inertia_world(ws, b);
    const Eigen::Vector3d f = Model::mass[b] * (m.a_C[b] - g);
    const Eigen::Vector3d n = I * m.omega_dot[b] + m.omega[b].cross(I * m.omega[b]);
    h_ref += J[b].template topRows<3>().transpose() * f + J[b].template bottomRows<3>().transpose() * n;
  }
  return (h - h_ref).cwiseAbs().maxCoeff();
}

// Gravity torques against the gradient of the potential energy, and against h(q, 0).
template <class Model>
double gravity_torques_error(const Configuration<Model>& q, double eps = 1e-6) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  Velocity<Model> g_q, h0;
  rbd::gravity_torques(ws, g_q);
  rbd::bias_forces(ws, Velocity<Model>::Zero().eval(), h0);
  const Eigen::Vector3d g = Eigen::Map<const Eigen::Vector3d>(Model::gravity.data());
  auto potential = [&](const Configuration<Model>& qq) {
    Workspace<Model> w;
    rbd::forward_kinematics(qq, w);
    double V = 0.0;
    for (int b = 0; b < Model::n_bodies; ++b) V -= Model::mass[b] * g.dot(body_sample(w, b).p_IC);
    return V;
  };
  double err = (g_q - h0).cwiseAbs().maxCoeff();
  for (int k = 0; k < Model::nv; ++k) {
    const double dV = (potential(integrate(q, unit_velocity<Model>(k), eps)) -
                       potential(integrate(q, unit_velocity<Model>(k), -eps))) / (2.0 * eps);
    err = std::max(err, std::abs(dV - g_q[k]));
  }
  return err;
}

// h(q, nu) - g(q) = C(q, nu) nu is quadratic in nu: h(q, 2 nu) - g = 4 (h(q, nu) - g).
template <class Model>
double bias_forces_quadratic_error(const Configuration<Model>& q, const Velocity<Model>& nu) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  Velocity<Model> g_q, h1, h2;
  rbd::gravity_torques(ws, g_q);
  rbd::bias_forces(ws, nu, h1);
  rbd::bias_forces(ws, (2.0 * nu).eval(), h2);
  return ((h2 - g_q) - 4.0 * (h1 - g_q)).cwiseAbs().maxCoeff();
}

// Energy balance: d/dt (1/2 nu^T M nu) = nu^T (tau - g) for M nu_dot + h = tau, for any
// nu_dot. Along the constant-velocity path this is nu^T (h - g) = 1/2 nu^T M_dot nu
// (the skew symmetry of M_dot - 2C projected on nu), with M_dot by differences.
template <class Model>
double energy_balance_error(const Configuration<Model>& q, const Velocity<Model>& nu, double eps = 1e-6) {
  Workspace<Model> ws, wp, wm;
  rbd::forward_kinematics(q, ws);
  Velocity<Model> g_q, h;
  rbd::gravity_torques(ws, g_q);
  rbd::bias_forces(ws, nu, h);
  rbd::MassMatrix<Model> Mp, Mm;
  rbd::forward_kinematics(integrate(q, nu, eps), wp);
  rbd::forward_kinematics(integrate(q, nu, -eps), wm);
  rbd::mass_matrix(wp, Mp);
  rbd::mass_matrix(wm, Mm);
  const double T_dot = 0.5 * nu.dot((Mp - Mm) * nu) / (2.0 * eps);
  return std::abs(nu.dot(h - g_q) - T_dot);
}

// Centre of mass against the mass-weighted mean of the bodies' centres of mass.
template <class Model>
double center_of_mass_error(const Configuration<Model>& q) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double m = 0.0;
  for (int b = 0; b < Model::n_bodies; ++b) {
    sum += Model::mass[b] * body_sample(ws, b).p_IC;
    m += Model::mass[b];
  }
  return (rbd::center_of_mass(ws) - sum / m).cwiseAbs().maxCoeff();
}

// Centroidal momentum (both A_G nu and centroidal_momentum) against the sum of body momenta
// from differences of body poses.
template <class Model>
double centroidal_momentum_error(const Configuration<Model>& q, const Velocity<Model>& nu, double eps = 1e-6) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  rbd::CentroidalMatrix<Model> A_G;
  rbd::centroidal_momentum_matrix(ws, A_G);
  const rbd::Vector6 h_A = A_G * nu;
  const rbd::Vector6 h_G = rbd::centroidal_momentum(ws, nu);
  const Eigen::Vector3d p_G = rbd::center_of_mass(ws);
  const BodyMotion<Model> m = body_motion_fd(q, nu, eps);
  rbd::Vector6 ref = rbd::Vector6::Zero();
  for (int b = 0; b < Model::n_bodies; ++b) {
    const Eigen::Vector3d p = Model::mass[b] * m.v_C[b];
    ref.head<3>() += p;
    ref.tail<3>() += (body_sample(ws, b).p_IC - p_G).cross(p) + body_inertia_world(ws, b) * m.omega[b];
  }
  return std::max((h_A - ref).cwiseAbs().maxCoeff(), (h_G - ref).cwiseAbs().maxCoeff());
}

// Total energy (kinetic + potential) of the model at (q, nu).
template <class Model>
double total_energy(const Configuration<Model>& q, const Velocity<Model>& nu) {
  Workspace<Model> ws;
  rbd::forward_kinematics(q, ws);
  rbd::MassMatrix<Model> M;
  rbd::mass_matrix(ws, M);
  const Eigen::Vector3d g = Eigen::Map<const Eigen::Vector3d>(Model::gravity.data());
  double V = 0.0;
  for (int b = 0; b < Model::n_bodies; ++b) V -= Model::mass[b] * g.dot(body_sample(ws, b).p_IC);
  return 0.5 * nu.dot(M * nu) + V;
}

// Free motion under gravity (tau = 0, no contacts), M nu_dot = -h, integrated by the
// explicit midpoint rule for `duration` seconds in steps of dt. Returns the largest change
// of total energy along the way relative to the scale max(|T|, |V|, 1 J). The midpoint rule
// is second order, so an exact M and h give a drift of order dt^2; an h that is not the bias
// of this M (wrong Coriolis terms, wrong gravity) gives a drift of order one.
template <class Model>
double free_motion_energy_drift(const Configuration<Model>& q0, const Velocity<Model>& nu0, double duration,
                                double dt) {
  auto acceleration = [](const Configuration<Model>& q, const Velocity<Model>& nu) {
    Workspace<Model> ws;
    rbd::forward_kinematics(q, ws);
    rbd::MassMatrix<Model> M;
    Velocity<Model> h;
    rbd::mass_matrix(ws, M);
    rbd::bias_forces(ws, nu, h);
    return Velocity<Model>(M.ldlt().solve(-h));
  };
  Configuration<Model> q = q0;
  Velocity<Model> nu = nu0;
  const double E0 = total_energy(q, nu);
  const double scale = std::max({std::abs(E0), 0.5 * std::abs(nu.dot(nu)), 1.0});
  double drift = 0.0;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int i = 0; i < steps; ++i) {
    const Velocity<Model> nu_mid = nu + 0.5 * dt * acceleration(q, nu);
    const Configuration<Model> q_mid = integrate(q, nu, 0.5 * dt);
    nu = nu + dt * acceleration(q_mid, nu_mid);
    q = integrate(q, nu_mid, dt);
    drift = std::max(drift, std::abs(total_energy(q, nu) - E0));
  }
  return drift / scale;
}

}  // namespace ergolift::testing
