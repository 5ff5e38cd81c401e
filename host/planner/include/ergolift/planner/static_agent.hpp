#pragma once
// One agent (robot or human) of the posture planner: its configuration from the planner's
// variables, and the static generalised forces with their exact derivatives.
//
// Variables of an agent: x = [p_IB (3); theta (3); s (n_joints)], where the base orientation
// is R_IB = exp([theta]x) * R_nominal (theta a rotation vector about inertial axes, zero at the
// nominal placement). With the left Jacobian J_l(theta) of SO(3), omega_IB = J_l(theta) theta_dot,
// so the mixed velocity is nu = T x_dot with T = blkdiag(I, J_l(theta), I).
//
// Statics. With contact wrenches w_i = [f_i; tau_i] applied to the agent at the origins of its
// contact frames (inertial axes), the generalised force
//     Q(q, w) = g(q) - sum_i J_i(q)^T w_i
// must vanish on the base rows (equilibrium) and equals the joint torques on the others.
// Q is computed with the generated kernels (gravity_torques, frame_jacobian). Its derivative
// in q is computed here in closed form: with every load expressed as a spatial force at the
// base origin B (inertial axes), Q_r = -S_r . E_r, where S_r is the motion subspace of
// coordinate r and E_r the total external load (gravity and contact wrenches, both fixed in
// the inertial frame) on the bodies that coordinate r moves. Moving coordinate k turns S_r
// into S_r + dq_k (S_k x S_r) when k is an ancestor of r, and moves the application points of
// the loads on the bodies both coordinates move with the point velocity of S_k.
#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/rbd/forward_kinematics.hpp"
#include "ergolift/rbd/jacobian.hpp"
#include "ergolift/rbd/rnea.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::planner {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// exp([theta]x) and the left Jacobian J_l(theta) of SO(3).
inline void so3_exp(const Eigen::Vector3d& theta, Eigen::Matrix3d& R, Eigen::Matrix3d& J_l) {
  const double t = theta.norm();
  const Eigen::Matrix3d K = skew(theta);
  double a, b, c;  // sin t / t, (1 - cos t) / t^2, (t - sin t) / t^3
  if (t < 1e-6) {
    a = 1.0 - t * t / 6.0;
    b = 0.5 - t * t / 24.0;
    c = 1.0 / 6.0 - t * t / 120.0;
  } else {
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / (t * t);
    c = (t - std::sin(t)) / (t * t * t);
  }
  R = Eigen::Matrix3d::Identity() + a * K + b * K * K;
  J_l = Eigen::Matrix3d::Identity() + b * K + c * K * K;
}

inline Eigen::Vector3d to_vec(const rbd::Vec3& v) { return {v[0], v[1], v[2]}; }
inline Eigen::Matrix3d to_mat(const rbd::Mat3& m) {
  Eigen::Matrix3d R;
  R << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return R;
}

template <class Model>
struct StaticAgent {
  static_assert(Model::floating_base, "the planner places floating-base agents");
  using AgentModel = Model;
  static constexpr int n = Model::n_joints;
  static constexpr int nv = Model::nv;
  static constexpr int nx = 6 + n;  // variables of the agent
  static constexpr int nb = Model::n_bodies;
  static constexpr int kMaxContacts = 4;

  using Config = rbd::Configuration<Model>;
  using Work = rbd::Workspace<Model>;
  using Vel = rbd::Velocity<Model>;
  using Jac = rbd::FrameJacobian<Model>;
  using XVec = Eigen::Matrix<double, nx, 1>;

  Eigen::Matrix3d R_nominal = Eigen::Matrix3d::Identity();
  std::array<int, kMaxContacts> contact_frame{};  // frame index of each contact of this agent
  int n_contacts = 0;

  // Evaluated by update().
  Config q;
  Work ws;
  Eigen::Matrix3d J_l = Eigen::Matrix3d::Identity();
  std::array<Jac, kMaxContacts> J_contact;
  std::array<Eigen::Isometry3d, kMaxContacts> X_contact;

  StaticAgent() {
    for (int b = 0; b < nb; ++b)
      for (int a = 0; a < nb; ++a) {
        int c = b;
        while (c > a) c = Model::parent[c];
        ancestor_[a][b] = (c == a);
      }
  }

  int add_contact(int frame) {
    contact_frame[n_contacts] = frame;
    return n_contacts++;
  }

  // Configuration from the variables; forward kinematics and the contact Jacobians.
  void update(const double* x) {
    q.p_IB = Eigen::Vector3d(x[0], x[1], x[2]);
    Eigen::Matrix3d R_delta;
    so3_exp(Eigen::Vector3d(x[3], x[4], x[5]), R_delta, J_l);
    q.R_IB = R_delta * R_nominal;
    for (int j = 0; j < n; ++j) q.s(j) = x[6 + j];
    rbd::forward_kinematics<Model>(q, ws);
    for (int i = 0; i < n_contacts; ++i) {
      rbd::frame_jacobian<Model>(ws, contact_frame[i], J_contact[i]);
      X_contact[i] = rbd::frame_pose<Model>(ws, contact_frame[i]);
    }
  }

  // A Jacobian in nu (rows x nv) as a Jacobian in the agent's variables (rows x nx).
  template <class In, class Out>
  void to_variables(const Eigen::MatrixBase<In>& J_nu, Eigen::MatrixBase<Out>& J_x) const {
    J_x = J_nu;
    J_x.template middleCols<3>(3) = J_nu.template middleCols<3>(3) * J_l;
  }

  // Q = g - sum J_i^T w_i with the kernels (w: contact wrenches of this agent, [f; tau]).
  void generalised_forces(const std::array<Eigen::Matrix<double, 6, 1>, kMaxContacts>& w,
                          Vel& Q) {
    rbd::gravity_torques<Model>(ws, Q);
    for (int i = 0; i < n_contacts; ++i) Q.noalias() -= J_contact[i].transpose() * w[i];
  }

  // dQ/dnu (nv x nv, exact; columns of the base translation are zero).
  void generalised_force_derivative(const Eigen::Vector3d& gravity,
                                    const std::array<Eigen::Matrix<double, 6, 1>, kMaxContacts>& w,
                                    Eigen::Matrix<double, nv, nv>& dQ) {
    // Subtree mass and first moment about B (inertial axes).
    std::array<double, nb> m;
    std::array<Eigen::Vector3d, nb> h;
    for (int b = 0; b < nb; ++b) {
      m[b] = Model::mass[b];
      h[b] = m[b] * (ws.p_BBb[b] + ws.R_IB[b] * to_vec(Model::p_BC[b]));
    }
    for (int b = nb - 1; b > 0; --b) {
      m[Model::parent[b]] += m[b];
      h[Model::parent[b]] += h[b];
    }
    // Contact points relative to B, and their bodies.
    std::array<Eigen::Vector3d, kMaxContacts> p;
    std::array<int, kMaxContacts> body;
    for (int i = 0; i < n_contacts; ++i) {
      p[i] = X_contact[i].translation() - ws.p_IB[0];
      body[i] = Model::frame_body[contact_frame[i]];
    }
    // Total load E (moment about B, force) on the subtree of each body.
    std::array<Eigen::Vector3d, nb> En, Ef;
    for (int b = 0; b < nb; ++b) {
      En[b] = h[b].cross(gravity);
      Ef[b] = m[b] * gravity;
      for (int i = 0; i < n_contacts; ++i)
        if (ancestor_[b][body[i]]) {
          En[b] += w[i].template tail<3>() + p[i].cross(w[i].template head<3>());
          Ef[b] += w[i].template head<3>();
        }
    }
    // Motion subspace of velocity coordinate r: (omega, v at B), and the body it moves
    // (0: the whole agent).
    auto subspace = [&](int r, Eigen::Vector3d& om, Eigen::Vector3d& v) {
      if (r < 3) {
        om.setZero();
        v = Eigen::Vector3d::Unit(r);
      } else if (r < 6) {
        om = Eigen::Vector3d::Unit(r - 3);
        v.setZero();
      } else {
        om = ws.S_omega[r - 5];
        v = ws.S_v[r - 5];
      }
    };
    auto body_of = [](int r) { return r < 6 ? 0 : r - 5; };
    // Moment change of the loads on the subtree of body a when coordinate k moves.
    auto moved_moment = [&](int a, const Eigen::Vector3d& om_k, const Eigen::Vector3d& v_k) {
      Eigen::Vector3d dn = (m[a] * v_k + om_k.cross(h[a])).cross(gravity);
      for (int i = 0; i < n_contacts; ++i)
        if (ancestor_[a][body[i]]) dn += (v_k + om_k.cross(p[i])).cross(w[i].template head<3>());
      return dn;
    };
    dQ.setZero();
    for (int k = 3; k < nv; ++k) {
      Eigen::Vector3d om_k, v_k;
      subspace(k, om_k, v_k);
      const int bk = body_of(k);
      for (int r = 0; r < nv; ++r) {
        Eigen::Vector3d om_r, v_r;
        subspace(r, om_r, v_r);
        const int br = body_of(r);
        const bool k_moves_r = (k < 6) || (r >= 6 && ancestor_[bk][br]);
        const bool r_above_k = !k_moves_r && ancestor_[br][bk];
        if (!k_moves_r && !r_above_k) continue;
        const int a = k_moves_r ? br : bk;  // the bodies both coordinates move
        double d = om_r.dot(moved_moment(a, om_k, v_k));
        if (k_moves_r && r >= 6) {  // the axis of r turns with k
          const Eigen::Vector3d dom = om_k.cross(om_r);
          const Eigen::Vector3d dv = om_k.cross(v_r) + v_k.cross(om_r);
          d += dom.dot(En[br]) + dv.dot(Ef[br]);
        }
        dQ(r, k) = -d;
      }
    }
  }

 private:
  std::array<std::array<bool, nb>, nb> ancestor_{};  // ancestor_[a][b]: a is b or above it
};

}  // namespace ergolift::planner
