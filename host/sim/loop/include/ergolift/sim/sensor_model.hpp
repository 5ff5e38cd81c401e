#pragma once
// The sensor model of the closed loop (closed_loop.hpp): the controller's inputs as the
// robot computer's sensors would give them, read from the world (the robot's and the box's
// poses and velocities) and from the person's driver (person_driver.hpp: their state, the
// wrenches their force shoes measure, their momentum rate). Only the shoes are noisy: white
// Gaussian noise of SimOptions' standard deviations, from one seeded generator, so that a
// run is repeatable. With SimOptions::base "estimate" the robot's base position and linear
// velocity are the robot's own estimate (estimation::BaseEstimator: an ideal IMU, the joint
// encoders and the feet's measured normal forces), started from the world's at the first
// tick, and its error against the world's is measured. With SimOptions::box "estimate" the
// box's pose and twist are estimation::ObjectEstimator's, from the robot's hands (at the base
// the controller sees) and the person's, reset to the world's box at the first tick.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include <Eigen/Core>

#include "ergolift/estimation/base_estimator.hpp"
#include "ergolift/estimation/object_estimator.hpp"
#include "ergolift/sim/foot_normal_forces.hpp"
#include "ergolift/sim/person_driver.hpp"
#include "ergolift/sim/simulation.hpp"
#include "ergolift/sim/world.hpp"

namespace ergolift::sim {

template <class S>
class SensorModel {
 public:
  SensorModel(const SimOptions& opt, double object_estimate_robot_weight)
      : rng_(opt.seed), shoe_force_noise_(opt.shoe_force_noise), shoe_moment_noise_(opt.shoe_moment_noise),
        estimate_base_(opt.base == "estimate"), estimate_box_(opt.box == "estimate"),
        robot_weight_(object_estimate_robot_weight), imu_rng_(opt.seed + 1),
        imu_orientation_noise_(opt.imu_orientation_noise), imu_gyro_noise_(opt.imu_gyro_noise) {}

  void read(const World& world, const typename PersonDriver<S>::Tick& person, double t,
            control::ControllerInputs<S>& in) {
    in.time = t;
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
    Eigen::VectorXd s, nu;
    world.robot_state(p, R, s, nu);
    in.q_robot.p_IB = p;
    in.q_robot.R_IB = R;
    in.q_robot.s = s;
    in.nu_robot = nu;
    if (estimate_base_) estimate_base(world, in);
    world.object_state(p, R, nu);
    in.q_object.p_IB = p;
    in.q_object.R_IB = R;
    in.nu_object = nu;
    in.q_human = person.state.q;
    in.nu_human = person.state.nu;
    in.human_timestamp = t;
    // Every component draws its sample, whatever its deviation, to keep the sequence.
    for (int i = 0; i < person.w_feet.size(); ++i)
      in.shoe_wrenches(i) =
          person.w_feet(i) + gauss_(rng_) * ((i % 6) < 3 ? shoe_force_noise_ : shoe_moment_noise_);
    in.human_momentum_rate = person.momentum_rate;
    if (estimate_box_) estimate_box(in);
  }

  // The base estimate's figures, into the report.
  void fill(SimReport& r) const {
    r.base = estimate_base_ ? "estimate" : "truth";
    r.base_position_error_max = position_error_max_;
    r.base_velocity_error_max = velocity_error_max_;
    r.base_orientation_error_max = orientation_error_max_;
    r.base_stance_switches = estimator_.switches();
    r.box = estimate_box_ ? "estimate" : "truth";
    r.box_estimate_position_error_max = box_position_error_max_;
    r.box_estimate_orientation_error_max = box_orientation_error_max_;
    r.box_estimate_yaw_error_max = box_yaw_error_max_;
  }

 private:
  // in.q_robot and in.nu_robot hold the world's state; the base's position and linear
  // velocity become the estimate's (the IMU gives the orientation and angular velocity).
  void estimate_base(const World& world, control::ControllerInputs<S>& in) {
    using Robot = typename S::Robot;
    if (!base_started_) {
      estimator_.reset(in.q_robot);
      base_started_ = true;
    }
    const std::array<double, 2> fz = robot_foot_normal_forces<S>(world);
    // The IMU: the world's orientation and angular velocity (base frame) with white noise
    // (its own generator, so that the shoes' noise sequence is the same with or without it).
    Eigen::Vector3d tilt, gyro_error;
    for (int a = 0; a < 3; ++a) tilt(a) = imu_orientation_noise_ * gauss_(imu_rng_);
    for (int a = 0; a < 3; ++a) gyro_error(a) = imu_gyro_noise_ * gauss_(imu_rng_);
    const Eigen::Matrix3d R_imu =
        in.q_robot.R_IB * (tilt.norm() > 0.0 ? Eigen::AngleAxisd(tilt.norm(), tilt.normalized()).toRotationMatrix()
                                             : Eigen::Matrix3d::Identity());
    const Eigen::Vector3d omega_B = in.q_robot.R_IB.transpose() * in.nu_robot.template segment<3>(3) + gyro_error;
    estimator_.update(R_imu, omega_B, in.q_robot.s, in.nu_robot.template tail<Robot::n_joints>(), fz);
    position_error_max_ = std::max(position_error_max_, (estimator_.configuration().p_IB - in.q_robot.p_IB).norm());
    velocity_error_max_ = std::max(
        velocity_error_max_, (estimator_.velocity().template head<3>() - in.nu_robot.template head<3>()).norm());
    orientation_error_max_ = std::max(orientation_error_max_,
                                      Eigen::AngleAxisd(R_imu * in.q_robot.R_IB.transpose()).angle());
    in.q_robot.p_IB = estimator_.configuration().p_IB;
    in.q_robot.R_IB = R_imu;
    in.nu_robot.template head<6>() = estimator_.velocity().template head<6>();
  }

  // in.q_object and in.nu_object hold the world's box; they become the estimate's.
  void estimate_box(control::ControllerInputs<S>& in) {
    if (!box_started_) {
      box_estimator_.reset(in.q_robot, in.q_human, in.q_object.p_IB, in.q_object.R_IB, robot_weight_);
      box_started_ = true;
    }
    box_estimator_.update(in.q_robot, in.nu_robot, in.q_human, in.nu_human);
    const Eigen::Matrix3d R_err = box_estimator_.rotation() * in.q_object.R_IB.transpose();
    box_position_error_max_ = std::max(box_position_error_max_, (box_estimator_.position() - in.q_object.p_IB).norm());
    box_orientation_error_max_ = std::max(box_orientation_error_max_, Eigen::AngleAxisd(R_err).angle());
    box_yaw_error_max_ = std::max(box_yaw_error_max_, std::abs(std::atan2(R_err(1, 0), R_err(0, 0))));
    in.q_object.p_IB = box_estimator_.position();
    in.q_object.R_IB = box_estimator_.rotation();
    in.nu_object.template head<6>() = box_estimator_.twist();
  }

  std::mt19937 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double shoe_force_noise_, shoe_moment_noise_;
  bool estimate_base_ = false, base_started_ = false;
  bool estimate_box_ = false, box_started_ = false;
  double robot_weight_ = 0.5;
  estimation::ObjectEstimator<S> box_estimator_;
  double box_position_error_max_ = 0.0, box_orientation_error_max_ = 0.0, box_yaw_error_max_ = 0.0;
  estimation::BaseEstimator<S> estimator_;
  double position_error_max_ = 0.0, velocity_error_max_ = 0.0, orientation_error_max_ = 0.0;
  std::mt19937 imu_rng_;
  double imu_orientation_noise_ = 0.0, imu_gyro_noise_ = 0.0;
};

}  // namespace ergolift::sim
