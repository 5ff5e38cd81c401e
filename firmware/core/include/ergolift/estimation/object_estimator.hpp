#pragma once
// The box's pose and twist from the positions of the hands that hold it. The paper
// estimated the box from the person's kinematics alone and names that as the cause of its
// worst axis (yaw); here the robot's own hands, read from its encoders, join the person's.
//
// At the grasp (reset) each hand's point is recorded in the box frame (d_k). Each tick the
// hands' points p_k (forward kinematics of both agents) give the box's pose as the rigid
// motion that best carries the d_k onto them, weighted (Kabsch: the SVD of the weighted
// cross-covariance): the robot's hands share the weight w (the scenario's
// object_estimate_robot_weight), the person's 1 − w. With the four hands of a two-handed
// grasp by each agent the points span the box's handles and fix every axis; with the weight
// on one agent's two hands alone, their line fixes two axes and the third keeps its last
// value. The twist is the weighted least-squares rigid motion of the hands' point
// velocities, v_k = v_O + ω × (p_k − p_O). Only the hands' positions are used: the
// orientation of a hand about a handle it grips, or of a suit's hand segment, is no measure
// of the box's. Allocation-free.
#include <array>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "ergolift/contract/contacts.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"
#include "ergolift/rbd/jacobian.hpp"
#include "ergolift/rbd/types.hpp"
#include "ergolift/spatial/skew.hpp"

namespace ergolift::estimation {

template <class S>
class ObjectEstimator {
 public:
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  static constexpr int kMaxHands = 4;

  ObjectEstimator() noexcept {
    for (const auto& c : S::contacts) {
      if (c.kind != control::ContactKind::grasp || hands_ == kMaxHands) continue;
      agent_[hands_] = c.agent;
      frame_[hands_] = c.frame;
      ++hands_;
    }
  }

  // At the grasp: the agents' configurations and the box's pose then; `robot_weight` is w.
  void reset(const rbd::Configuration<Robot>& q_robot, const rbd::Configuration<Human>& q_human,
             const Eigen::Vector3d& p_IO, const Eigen::Matrix3d& R_IO, double robot_weight) noexcept {
    int n_robot = 0, n_human = 0;
    for (int k = 0; k < hands_; ++k) (agent_[k] == control::Agent::robot ? n_robot : n_human)++;
    const double w = n_human == 0 ? 1.0 : n_robot == 0 ? 0.0 : robot_weight;
    for (int k = 0; k < hands_; ++k)
      weight_[k] = agent_[k] == control::Agent::robot ? w / n_robot : (1.0 - w) / n_human;
    hand_points(q_robot, q_human);
    for (int k = 0; k < hands_; ++k) d_[k] = R_IO.transpose() * (p_[k] - p_IO);
    p_IO_ = p_IO;
    R_IO_ = R_IO;
    twist_.setZero();
  }

  void update(const rbd::Configuration<Robot>& q_robot, const rbd::Velocity<Robot>& nu_robot,
              const rbd::Configuration<Human>& q_human, const rbd::Velocity<Human>& nu_human) noexcept {
    hand_points(q_robot, q_human);
    hand_velocities(nu_robot, nu_human);
    register_points();
    fit_twist();
  }

  [[nodiscard]] const Eigen::Vector3d& position() const noexcept { return p_IO_; }
  [[nodiscard]] const Eigen::Matrix3d& rotation() const noexcept { return R_IO_; }
  // [velocity of the box origin; angular velocity], inertial axes.
  [[nodiscard]] const Eigen::Matrix<double, 6, 1>& twist() const noexcept { return twist_; }
  [[nodiscard]] int hands() const noexcept { return hands_; }

 private:
  void hand_points(const rbd::Configuration<Robot>& q_robot, const rbd::Configuration<Human>& q_human) noexcept {
    rbd::forward_kinematics<Robot>(q_robot, ws_robot_);
    rbd::forward_kinematics<Human>(q_human, ws_human_);
    for (int k = 0; k < hands_; ++k)
      p_[k] = agent_[k] == control::Agent::robot ? rbd::frame_position<Robot>(ws_robot_, frame_[k])
                                                 : rbd::frame_position<Human>(ws_human_, frame_[k]);
  }

  void hand_velocities(const rbd::Velocity<Robot>& nu_robot, const rbd::Velocity<Human>& nu_human) noexcept {
    for (int k = 0; k < hands_; ++k) {
      if (agent_[k] == control::Agent::robot) {
        rbd::frame_jacobian<Robot>(ws_robot_, frame_[k], J_robot_);
        v_[k] = J_robot_.template topRows<3>() * nu_robot;
      } else {
        rbd::frame_jacobian<Human>(ws_human_, frame_[k], J_human_);
        v_[k] = J_human_.template topRows<3>() * nu_human;
      }
    }
  }

  // The weighted rigid registration of the d_k onto the p_k.
  void register_points() noexcept {
    Eigen::Vector3d p_mean = Eigen::Vector3d::Zero(), d_mean = Eigen::Vector3d::Zero();
    double total = 0.0;
    for (int k = 0; k < hands_; ++k) {
      p_mean += weight_[k] * p_[k];
      d_mean += weight_[k] * d_[k];
      total += weight_[k];
    }
    p_mean /= total;
    d_mean /= total;
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // Σ w (d − d̄)(p − p̄)ᵀ: box-frame points against where they are
    for (int k = 0; k < hands_; ++k) H += weight_[k] * (d_[k] - d_mean) * (p_[k] - p_mean).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d sigma = svd.singularValues();
    if (sigma(1) > 1e-9 * std::max(sigma(0), 1e-12)) {
      // Points that span a plane: every axis fixed.
      Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
      D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
      R_IO_ = svd.matrixV() * D * svd.matrixU().transpose();
    } else if (sigma(0) > 0.0) {
      // Points on a line: the last orientation turned the least that puts the line there
      // (H = σ u vᵀ: u the line in the box frame, v where it is, signs matched).
      const Eigen::Vector3d predicted = R_IO_ * svd.matrixU().col(0);
      R_IO_ = Eigen::Quaterniond::FromTwoVectors(predicted, svd.matrixV().col(0)).toRotationMatrix() * R_IO_;
    }
    p_IO_ = p_mean - R_IO_ * d_mean;
  }

  // min Σ w ‖v_O + ω × (p_k − p_O) − v_k‖², damped on ω so that a rotation about a line of
  // points (which moves none of them) is zero.
  void fit_twist() noexcept {
    Eigen::Matrix<double, 6, 6> N = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    for (int k = 0; k < hands_; ++k) {
      Eigen::Matrix<double, 3, 6> A;
      A.leftCols<3>().setIdentity();
      A.rightCols<3>() = -spatial::skew(p_[k] - p_IO_);  // ω × r = −[r]× ω
      N += weight_[k] * A.transpose() * A;
      b += weight_[k] * A.transpose() * v_[k];
    }
    N.bottomRightCorner<3, 3>() += 1e-9 * Eigen::Matrix3d::Identity();
    twist_ = N.ldlt().solve(b);
  }

  int hands_ = 0;
  std::array<control::Agent, kMaxHands> agent_{};
  std::array<int, kMaxHands> frame_{};
  std::array<double, kMaxHands> weight_{};
  std::array<Eigen::Vector3d, kMaxHands> d_{}, p_{}, v_{};
  Eigen::Vector3d p_IO_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_IO_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 6, 1> twist_ = Eigen::Matrix<double, 6, 1>::Zero();
  rbd::Workspace<Robot> ws_robot_;
  rbd::Workspace<Human> ws_human_;
  rbd::FrameJacobian<Robot> J_robot_;
  rbd::FrameJacobian<Human> J_human_;
};

}  // namespace ergolift::estimation
