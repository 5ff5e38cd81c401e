#pragma once
// The controller's inputs from what the robot computer itself measures, for a generated
// scenario S: its joints (the drives), its base IMU and feet's normal forces, and the
// person's state as it arrives from the suit (in the suit's own world frame). The base is
// BaseEstimator's, the box ObjectEstimator's.
//
// At the start (reset) the robot and the box are localized once in the world frame (the
// robot and the box placed at marked spots), and the suit's frame is registered to it by
// the grasp: while both hold the box, the person's hands are at the box's handles, so the
// offset that carries the person's hands (suit frame) onto their handles (world frame) is
// the suit's origin in the world. Only a translation: the suit's orientations and the
// robot's IMU share gravity and heading (magnetometers, or a heading calibration done
// before). Between the person's samples (the suit's 60-100 Hz against the loop's 1 kHz) the
// person's configuration is carried forward along their last velocity for the sample's age,
// so that the box's estimate and the coupled model do not jump at every new sample.
// Allocation-free after construction.
#include <algorithm>
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/contract/contacts.hpp"
#include "ergolift/control/io.hpp"
#include "ergolift/estimation/base_estimator.hpp"
#include "ergolift/estimation/object_estimator.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"

namespace ergolift::estimation {

template <class S>
class OwnEstimates {
 public:
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  using Object = typename S::Object;
  using Inputs = control::ControllerInputs<S>;
  using Joints = Eigen::Matrix<double, Robot::n_joints, 1>;

  // `in` holds the robot's joints, the person's state (suit frame) and the start's robot base
  // and box poses (world frame); the robot's IMU orientation replaces the base's. The loop's
  // period and the person's time constant (the scenario's human_state_time_constant) set
  // how fast the person follows each new sample.
  void reset(const Inputs& in, const Eigen::Matrix3d& R_IB_imu, double object_robot_weight, double period_s = 1e-3,
             double person_time_constant_s = 0.02) noexcept {
    period_s_ = period_s;
    blend_ = person_time_constant_s > 0.0 ? std::min(1.0, period_s / person_time_constant_s) : 1.0;
    person_started_ = false;
    rbd::Configuration<Robot> q_robot = in.q_robot;
    q_robot.R_IB = R_IB_imu;
    base_.reset(q_robot);
    suit_origin_ = grasp_registration(in);
    rbd::Configuration<Human> q_human = in.q_human;
    q_human.p_IB += suit_origin_;
    box_.reset(q_robot, q_human, in.q_object.p_IB, in.q_object.R_IB, object_robot_weight);
  }

  // One cycle: `in` holds the joints and the person's newest state (suit frame), measured
  // `person_age_s` ago; its base, its person (carried to now) and its box become the
  // estimates (world frame).
  void update(const Eigen::Matrix3d& R_IB_imu, const Eigen::Vector3d& omega_B_imu,
              const std::array<double, 2>& foot_normal_force, double person_age_s, Inputs& in) noexcept {
    predict_person(person_age_s, in.nu_human, in.q_human);
    follow_person(in);
    const Joints s = in.q_robot.s;
    const Joints s_dot = in.nu_robot.template tail<Robot::n_joints>();
    base_.update(R_IB_imu, omega_B_imu, s, s_dot, foot_normal_force);
    in.q_robot = base_.configuration();
    in.nu_robot.template head<6>() = base_.velocity().template head<6>();
    box_.update(in.q_robot, in.nu_robot, in.q_human, in.nu_human);
    in.q_object.p_IB = box_.position();
    in.q_object.R_IB = box_.rotation();
    in.nu_object.template head<6>() = box_.twist();
  }

  [[nodiscard]] const Eigen::Vector3d& suit_origin() const noexcept { return suit_origin_; }
  [[nodiscard]] const BaseEstimator<S>& base() const noexcept { return base_; }
  [[nodiscard]] const ObjectEstimator<S>& box() const noexcept { return box_; }

 private:
  // q(t + dt) to first order: the base along its velocity and angular velocity (inertial
  // axes), the joints along theirs.
  static void predict_person(double dt, const rbd::Velocity<Human>& nu, rbd::Configuration<Human>& q) noexcept {
    if (!(dt > 0.0)) return;
    q.p_IB += dt * nu.template head<3>();
    const Eigen::Vector3d rotation = dt * nu.template segment<3>(3);
    const double angle = rotation.norm();
    if (angle > 0.0) q.R_IB = Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix() * q.R_IB;
    q.s += dt * nu.template tail<Human::n_joints>();
  }

  // The person the loop uses moves along the velocity each period and is drawn toward the
  // newest sample's prediction (in the world frame) by blend_ per period: each new sample
  // corrects the configuration over the time constant instead of stepping it, which the
  // references' advancement (its gain on the person's hands) would turn into a force spike.
  void follow_person(Inputs& in) noexcept {
    in.q_human.p_IB += suit_origin_;
    if (!person_started_) {
      q_person_ = in.q_human;
      person_started_ = true;
      return;
    }
    predict_person(period_s_, in.nu_human, q_person_);
    q_person_.p_IB += blend_ * (in.q_human.p_IB - q_person_.p_IB);
    q_person_.s += blend_ * (in.q_human.s - q_person_.s);
    const Eigen::AngleAxisd error(in.q_human.R_IB * q_person_.R_IB.transpose());
    q_person_.R_IB = Eigen::AngleAxisd(blend_ * error.angle(), error.axis()).toRotationMatrix() * q_person_.R_IB;
    in.q_human = q_person_;
  }

  // The mean, over the person's hands, of (handle in the world) − (hand in the suit frame).
  Eigen::Vector3d grasp_registration(const Inputs& in) noexcept {
    rbd::forward_kinematics<Human>(in.q_human, ws_human_);
    rbd::forward_kinematics<Object>(in.q_object, ws_object_);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (const auto& c : S::contacts) {
      if (c.agent != control::Agent::human || c.kind != control::ContactKind::grasp) continue;
      sum += rbd::frame_position<Object>(ws_object_, c.object_frame) - rbd::frame_position<Human>(ws_human_, c.frame);
      ++n;
    }
    return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Zero();
  }

  BaseEstimator<S> base_;
  ObjectEstimator<S> box_;
  Eigen::Vector3d suit_origin_ = Eigen::Vector3d::Zero();
  rbd::Configuration<Human> q_person_;
  bool person_started_ = false;
  double period_s_ = 1e-3, blend_ = 1.0;
  rbd::Workspace<Human> ws_human_;
  rbd::Workspace<Object> ws_object_;
};

}  // namespace ergolift::estimation
