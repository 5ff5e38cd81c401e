#pragma once
// What a tick reads and what it returns: plain fixed-size structs, the same on the robot,
// in the simulator and in tests.
#include <cstdint>

#include <Eigen/Core>

#include "ergolift/control/coupled_sizes.hpp"
#include "ergolift/qp/status.hpp"
#include "ergolift/rbd/types.hpp"

namespace ergolift::control {

enum class TickStatus : std::uint8_t {
  ok = 0,
  qp_failed_holding = 1,  // the QP failed; the previous torques are held (bounded ticks)
  qp_failed = 2,          // the QP failed for longer than the hold: torques are zero
  invalid_input = 3,      // NaN/Inf in the inputs or a mass matrix that is not definite
  not_active = 4,         // tick() called before activate() or after deactivate()
  qp_relaxed = 5,         // the QP failed; the torques solve it with the tasks as costs
                          // (the contacts' cones kept): a best effort, not the controller
};

enum class ControllerStatus : std::uint8_t {
  ok = 0,
  bad_parameters = 1,
  not_configured = 2,
  invalid_state = 3,
};

template <class S>
struct ControllerInputs {
  using Sizes = CoupledSizes<S>;
  double time = 0.0;  // s
  // Robot: joint encoders and the base estimate.
  rbd::Configuration<typename S::Robot> q_robot;
  rbd::Velocity<typename S::Robot> nu_robot = rbd::Velocity<typename S::Robot>::Zero();
  // Person: estimated state, shoe wrenches (at the sole frames, inertial orientation, in
  // the order of the human's foot contacts) and the estimated momentum rate.
  rbd::Configuration<typename S::Human> q_human;
  rbd::Velocity<typename S::Human> nu_human = rbd::Velocity<typename S::Human>::Zero();
  Eigen::Matrix<double, 6 * Sizes::n_contacts_human, 1> shoe_wrenches =
      Eigen::Matrix<double, 6 * Sizes::n_contacts_human, 1>::Zero();
  Vector6d human_momentum_rate = Vector6d::Zero();
  double human_timestamp = 0.0;
  // Object pose and twist (mixed) from vision or from the person's hands.
  rbd::Configuration<typename S::Object> q_object;
  rbd::Velocity<typename S::Object> nu_object = rbd::Velocity<typename S::Object>::Zero();
};

// Per-phase compute time of one tick, in nanoseconds (zero without a clock).
struct TickTimings {
  std::uint64_t dynamics_ns = 0;    // kinematics and dynamics kernels
  std::uint64_t assembly_ns = 0;    // tasks, cones, inverse dynamics, QP matrices
  std::uint64_t qp_ns = 0;
  std::uint64_t total_ns = 0;
};

template <class S>
struct ControllerOutputs {
  using Sizes = CoupledSizes<S>;
  TickStatus status = TickStatus::not_active;
  Eigen::Matrix<double, Sizes::nj_robot, 1> tau_robot =
      Eigen::Matrix<double, Sizes::nj_robot, 1>::Zero();
  Eigen::Matrix<double, Sizes::nj_human, 1> tau_human =
      Eigen::Matrix<double, Sizes::nj_human, 1>::Zero();  // the person's estimated torques
  Eigen::Matrix<double, Sizes::n_wrench, 1> wrenches =
      Eigen::Matrix<double, Sizes::n_wrench, 1>::Zero();   // f*, scenario contact order
  double psi = 0.0;
  double psi_dot = 0.0;
  Eigen::Matrix<double, Sizes::nj_robot, 1> s_des =
      Eigen::Matrix<double, Sizes::nj_robot, 1>::Zero();
  Eigen::Vector3d p_object_des = Eigen::Vector3d::Zero();
  Eigen::Vector3d object_position_error = Eigen::Vector3d::Zero();     // p - p_des
  Eigen::Vector3d object_orientation_error = Eigen::Vector3d::Zero();  // sk(R R_desᵀ)ᵛ
  // How far the box's position that the person's hands carry it to (their midpoint and the
  // offset of activation) lies from the box's measured position, m, whatever the references
  // follow: the person's data leaving the box the robot holds (the supervisor's references
  // watch).
  double reference_discrepancy = 0.0;
  // The angle between the box's up axis and the one it is held at (rad): a box the person
  // let go of swings about the robot's point holds (the supervisor's tilt watch).
  double object_tilt = 0.0;
  Eigen::Vector3d p_com_des = Eigen::Vector3d::Zero();
  Vector6d robot_momentum_error = Vector6d::Zero();                    // L - L_des
  qp::QpStatus qp_status = qp::QpStatus::invalid_input;
  int qp_iterations = 0;
  double qp_objective = 0.0;
  int failed_ticks = 0;  // consecutive ticks with a failed QP
  TickTimings timings;
};

}  // namespace ergolift::control
