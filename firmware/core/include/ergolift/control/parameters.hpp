#pragma once
// Every number the controller uses, with the paper's values as defaults. Filled at
// configuration (firmware/config reads them from the scenario and the references file).
#include <array>

#include <Eigen/Core>

#include "ergolift/control/contact_cone.hpp"
#include "ergolift/control/coupled_sizes.hpp"

namespace ergolift::control {

// Most reference postures a controller holds (n_ref + 1 <= kMaxPostures).
inline constexpr int kMaxPostures = 32;

template <class S>
struct ControllerParameters {
  using Sizes = CoupledSizes<S>;
  using RobotJoints = Eigen::Matrix<double, Sizes::nj_robot, 1>;

  double period = 0.001;  // s

  // Robot momentum task: Ldot* = Ldot_des - K_d (L - L_des), linear then angular. The
  // linear momentum reference carries the CoM error: L_des = [m (pdot_G,des +
  // K_com (p_G,des - p_G)); 0], which makes the CoM track the posture's CoM.
  Vector6d robot_momentum_gain = (Vector6d() << 50, 50, 100, 0.25, 0.25, 0.25).finished();
  Eigen::Vector3d robot_com_gain{12.5, 12.5, 25.0};  // 1/s: critically damped with K_d
  // Posture feedback inside the angular momentum reference: L_des,ang = −K_q [A_G Δq]_ang,
  // the angular momentum of the velocity −K_q Δq that would take the robot to its placed
  // reference (Δq: base pose and joints against the reference's). The postural task acts in
  // the null space of the contacts and of the momentum, so without this term nothing brings
  // back the whole-body motions that change the angular momentum (the trunk pitching over the
  // hips, the elbows folding to keep the hands on the box): they are only damped, and drift.
  // 0 is the paper's controller (L_des,ang = 0); it needs an angular K_d of the same order.
  double robot_posture_momentum_gain = 0.0;  // 1/s

  // Object pose PD (position, then orientation through sk(R R_desᵀ)ᵛ).
  Vector6d object_kp = (Vector6d() << 50, 50, 100, 1.25, 2.5, 1.25).finished();
  Vector6d object_kd = (Vector6d() << 14.142135623730951, 14.142135623730951, 20,
                        2.23606797749979, 3.1622776601683795, 2.23606797749979)
                           .finished();

  // Robot postural task in the null space of the contact constraints.
  double postural_kp = 50.0;
  double postural_kd = 14.142135623730951;

  // QP cost: W_tau per agent, the shoe-wrench regularisation, and a Tikhonov term that
  // keeps the Hessian strictly convex.
  double torque_weight_robot = 1.0;
  double torque_weight_human = 1.0;
  double human_foot_wrench_weight = 1.0;
  double wrench_regularization = 1e-6;
  // Relative damping of the pseudo-inverse of Lambda = J M⁻¹ B.
  double pinv_damping = 1e-9;

  // One cone per contact, in the scenario's contact order.
  std::array<ConeParameters, Sizes::n_contacts> cones{};
  // Grasps: the cone's frame in the handle frame, its z opposite to the compression
  // direction (out of the object, into the hand). Default: compression along the handle's z.
  std::array<Eigen::Matrix3d, Sizes::n_contacts> R_handle_cone = [] {
    std::array<Eigen::Matrix3d, Sizes::n_contacts> R;
    R.fill(Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal());
    return R;
  }();

  // Grasps held at a point (the hand free to turn on the handle): their moments are zero
  // and their rotational constraint rows are dropped from the agent's Λ.
  std::array<bool, Sizes::n_contacts> point_grasp{};

  // Trajectory advancement.
  double advancement_gain = 3000.0;     // K_track
  double advancement_max_step = 0.5;    // largest change of psi in one tick
  int n_postures = 0;                   // n_ref + 1 reference postures
  std::array<RobotJoints, kMaxPostures> postures{};
  // Robot hand (contact index) that follows which human hand (contact index).
  std::array<std::array<int, 2>, 2> hand_pairs{{{-1, -1}, {-1, -1}}};

  // Failure handling until the supervisor exists: ticks to hold the last torques.
  int qp_failure_hold_ticks = 10;
};

}  // namespace ergolift::control
