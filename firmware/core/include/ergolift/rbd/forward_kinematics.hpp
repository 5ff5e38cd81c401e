#pragma once
// Forward kinematics: the pose of every body and the motion subspace of every joint, at the
// base origin in inertial axes (see types.hpp). Call it first on a workspace after every
// change of configuration; every other algorithm reads what it writes.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/rbd/joint_trigonometry.hpp"
#include "ergolift/contract/model.hpp"
#include "ergolift/rbd/model_traits.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::rbd {
namespace detail {

// R * Rot(axis_b, angle) with cos/sin of the angle, specialised for axes along +-e_k.
template <class Model, int b>
inline Eigen::Matrix3d rotate_about_joint_axis(const Eigen::Matrix3d& R, double c, double s) noexcept {
  constexpr Vec3 axis = Model::joint_axis[b];
  constexpr int k = aligned_axis(axis);
  if constexpr (k >= 0) {
    constexpr int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    if constexpr (axis[k] < 0.0) s = -s;
    Eigen::Matrix3d out;
    out.col(k) = R.col(k);
    out.col(k1) = c * R.col(k1) + s * R.col(k2);
    out.col(k2) = c * R.col(k2) - s * R.col(k1);
    return out;
  } else {
    const Eigen::Vector3d a = to_eigen(axis);
    const double v = 1.0 - c;
    Eigen::Matrix3d Rj;
    Rj << c + v * a.x() * a.x(), v * a.x() * a.y() - s * a.z(), v * a.x() * a.z() + s * a.y(),
          v * a.x() * a.y() + s * a.z(), c + v * a.y() * a.y(), v * a.y() * a.z() - s * a.x(),
          v * a.x() * a.z() - s * a.y(), v * a.y() * a.z() + s * a.x(), c + v * a.z() * a.z();
    return R * Rj;
  }
}

// R * axis_b, specialised for axes along +-e_k.
template <class Model, int b>
inline Eigen::Vector3d rotate_joint_axis(const Eigen::Matrix3d& R) noexcept {
  constexpr Vec3 axis = Model::joint_axis[b];
  constexpr int k = aligned_axis(axis);
  if constexpr (k >= 0) {
    if constexpr (axis[k] > 0.0) return R.col(k);
    else return -R.col(k);
  } else {
    return times_constant<axis>(R);
  }
}

}  // namespace detail

template <class Model>
[[gnu::flatten]] inline void forward_kinematics(const Configuration<Model>& q, Workspace<Model>& ws) noexcept {
  ws.R_IB[0] = q.R_IB;
  ws.p_IB[0] = q.p_IB;
  ws.p_BBb[0].setZero();
  ws.S_omega[0].setZero();
  ws.S_v[0].setZero();
  detail::JointTrigonometry<Model::n_joints> trig;
  detail::joint_trigonometry(q.s, trig);
  detail::static_for<1, Model::n_bodies>([&](auto body) {
    constexpr int b = decltype(body)::value;
    constexpr int p = Model::parent[b];
    constexpr JointType type = Model::joint_type[b];
    static_assert(p >= 0 && p < b, "bodies must be in topological order");
    static_assert(type == JointType::revolute || type == JointType::prismatic);
    const double s = q.s[b - 1];

    // Orientation of the joint frame (body b at s = 0) and position of the body origin at s = 0.
    Eigen::Matrix3d R_IJ;
    if constexpr (detail::is_identity(Model::R_PB0[b])) R_IJ = ws.R_IB[p];
    else R_IJ = detail::times_constant<Model::R_PB0[b]>(ws.R_IB[p]);
    Eigen::Vector3d p_IJ = ws.p_IB[p];
    if constexpr (!detail::is_zero(Model::p_PB0[b])) p_IJ += detail::times_constant<Model::p_PB0[b]>(ws.R_IB[p]);

    // The joint axis is fixed in both the joint frame and body b.
    const Eigen::Vector3d a_I = detail::rotate_joint_axis<Model, b>(R_IJ);
    if constexpr (type == JointType::revolute) {
      ws.R_IB[b] = detail::rotate_about_joint_axis<Model, b>(R_IJ, trig.cos[b - 1], trig.sin[b - 1]);
      ws.p_IB[b] = p_IJ;
      ws.p_BBb[b] = p_IJ - ws.p_IB[0];
      ws.S_omega[b] = a_I;
      ws.S_v[b] = ws.p_BBb[b].cross(a_I);  // velocity of the point at B: omega x (p_B - p_j)
    } else {
      ws.R_IB[b] = R_IJ;
      ws.p_IB[b] = p_IJ + s * a_I;
      ws.p_BBb[b] = ws.p_IB[b] - ws.p_IB[0];
      ws.S_omega[b].setZero();
      ws.S_v[b] = a_I;
    }
  });
  ws.inertias_valid = false;
  ws.subtree_inertias_valid = false;
  ws.subtree_mass_valid = false;
}

// Pose of frame `frame` in the inertial frame: [R_IF, p_IF].
template <class Model>
[[gnu::flatten]] inline Eigen::Isometry3d frame_pose(const Workspace<Model>& ws, int frame) noexcept {
  const int b = Model::frame_body[frame];
  Eigen::Isometry3d T_IF = Eigen::Isometry3d::Identity();
  T_IF.linear() = ws.R_IB[b] * detail::to_eigen(Model::R_BF[frame]);
  T_IF.translation() = ws.p_IB[b] + ws.R_IB[b] * detail::to_eigen(Model::p_BF[frame]);
  return T_IF;
}

// Position of frame `frame`'s origin in the inertial frame (cheaper than frame_pose()).
template <class Model>
[[gnu::flatten]] inline Eigen::Vector3d frame_position(const Workspace<Model>& ws, int frame) noexcept {
  const int b = Model::frame_body[frame];
  return ws.p_IB[b] + ws.R_IB[b] * detail::to_eigen(Model::p_BF[frame]);
}

}  // namespace ergolift::rbd
