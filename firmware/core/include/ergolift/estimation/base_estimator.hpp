#pragma once
// The robot's floating base from its own sensors (the paper's Assumption 1: a foot stays on
// the ground). The orientation and angular velocity are the IMU's (its own fusion's output,
// the IMU on the base link); the position and linear velocity come from the leg kinematics
// of the stance foot, whose contact point stays where it was when it became the stance foot:
//   p_IB = p_IF − R_IB p_BF(s),   v_IB = −ω_IB × (R_IB p_BF) − J_F,s(s) ṡ,
// with J_F,s the foot origin's Jacobian columns of the joints (inertial axes). The stance
// foot is the one with the larger measured normal force, by a hysteresis factor; on a switch
// the new stance foot is anchored where the estimate puts it at that instant, so that the
// estimate does not jump. Allocation-free; a pure function of its inputs and its anchors.
#include <array>
#include <cmath>

#include <Eigen/Core>

#include "ergolift/contract/contacts.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"
#include "ergolift/rbd/jacobian.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::estimation {

struct BaseEstimatorSettings {
  // The other foot becomes the stance foot when its normal force exceeds the stance
  // foot's by this factor (and the minimum below).
  double switch_ratio = 1.5;
  double min_stance_force = 20.0;  // N
};

template <class S>
class BaseEstimator {
 public:
  using Robot = typename S::Robot;
  using Joints = Eigen::Matrix<double, Robot::n_joints, 1>;

  BaseEstimator() noexcept {
    int k = 0;
    for (const auto& c : S::contacts)
      if (c.agent == control::Agent::robot && c.kind == control::ContactKind::foot && k < 2) foot_[k++] = c.frame;
    feet_ = k;
  }

  [[nodiscard]] int feet() const noexcept { return feet_; }

  // Anchors both feet where the configuration q puts them; stance: the first foot.
  void reset(const rbd::Configuration<Robot>& q, BaseEstimatorSettings settings = {}) noexcept {
    settings_ = settings;
    rbd::forward_kinematics<Robot>(q, ws_);
    for (int k = 0; k < feet_; ++k) anchor_[k] = rbd::frame_position<Robot>(ws_, foot_[k]);
    stance_ = 0;
    q_ = q;
    nu_.setZero();
  }

  // One tick: the IMU's orientation R_IB and angular velocity (base frame), the joints, and
  // each foot's measured normal force (in the order of the robot's foot contacts).
  void update(const Eigen::Matrix3d& R_IB_imu, const Eigen::Vector3d& omega_B_imu, const Joints& s,
              const Joints& s_dot, const std::array<double, 2>& normal_force) noexcept {
    q_.R_IB = R_IB_imu;
    q_.s = s;
    q_.p_IB.setZero();  // feet relative to the base origin, inertial axes
    rbd::forward_kinematics<Robot>(q_, ws_);
    std::array<Eigen::Vector3d, 2> r_BF{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // feet_ of them set
    for (int k = 0; k < feet_; ++k) r_BF[k] = rbd::frame_position<Robot>(ws_, foot_[k]);
    const Eigen::Vector3d p_IB = anchor_[stance_] - r_BF[stance_];
    if (feet_ == 2) {
      const int other = 1 - stance_;
      if (normal_force[other] > settings_.min_stance_force &&
          normal_force[other] > settings_.switch_ratio * normal_force[stance_]) {
        anchor_[other] = p_IB + r_BF[other];  // where the estimate puts it now: no jump
        stance_ = other;
        ++switches_;
      }
    }
    q_.p_IB = p_IB;
    const Eigen::Vector3d omega_IB = R_IB_imu * omega_B_imu;
    rbd::frame_jacobian<Robot>(ws_, foot_[stance_], J_);
    const Eigen::Vector3d v_IB = -omega_IB.cross(r_BF[stance_]) -
                                 J_.template block<3, Robot::n_joints>(0, 6) * s_dot;
    nu_.template head<3>() = v_IB;
    nu_.template segment<3>(3) = omega_IB;
    nu_.template tail<Robot::n_joints>() = s_dot;
  }

  [[nodiscard]] const rbd::Configuration<Robot>& configuration() const noexcept { return q_; }
  [[nodiscard]] const rbd::Velocity<Robot>& velocity() const noexcept { return nu_; }
  [[nodiscard]] int stance() const noexcept { return stance_; }  // index among the feet
  [[nodiscard]] long switches() const noexcept { return switches_; }
  [[nodiscard]] const Eigen::Vector3d& anchor(int foot) const noexcept { return anchor_[foot]; }

 private:
  BaseEstimatorSettings settings_{};
  std::array<int, 2> foot_{-1, -1};
  int feet_ = 0;
  std::array<Eigen::Vector3d, 2> anchor_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int stance_ = 0;
  long switches_ = 0;
  rbd::Configuration<Robot> q_;
  rbd::Velocity<Robot> nu_ = rbd::Velocity<Robot>::Zero();
  rbd::Workspace<Robot> ws_;
  rbd::FrameJacobian<Robot> J_;
};

}  // namespace ergolift::estimation
