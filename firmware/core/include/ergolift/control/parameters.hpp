#pragma once
// Every number the controller uses, starting from the scenario's defaults
// (scenario/defaults.hpp, the paper's values). Filled at configuration: firmware/config
// builds them from the generated scenario, the parameters file and the references file.
#include <array>

#include <Eigen/Core>

#include "ergolift/control/contact_cone.hpp"
#include "ergolift/control/coupled_sizes.hpp"
#include "ergolift/scenario/defaults.hpp"

namespace ergolift::control {

// Most reference postures a controller holds (n_ref + 1 <= kMaxPostures).
inline constexpr int kMaxPostures = 32;

namespace parameter_defaults {
template <int N>
Eigen::Matrix<double, N, 1> vector(const std::array<double, N>& values) {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(values.data());
}
}  // namespace parameter_defaults

template <class S>
struct ControllerParameters {
  using Sizes = CoupledSizes<S>;
  using RobotJoints = Eigen::Matrix<double, Sizes::nj_robot, 1>;

  double period = scenario::defaults::control_period[0];  // s

  // Robot momentum task: Ldot* = -K_d (L - L_des), linear then angular (the paper's L̇_des
  // feed-forward is zero: the references are postures, not momentum trajectories). The
  // linear momentum reference carries the CoM error: L_des = [m (pdot_G,des +
  // K_com (p_G,des - p_G)); 0], which makes the CoM track the posture's CoM.
  Vector6d robot_momentum_gain = parameter_defaults::vector<6>(scenario::defaults::robot_momentum_gain);
  Eigen::Vector3d robot_com_gain = parameter_defaults::vector<3>(scenario::defaults::robot_com_gain);  // 1/s
  // Posture feedback inside the angular momentum reference: L_des,ang = −K_q [A_G Δq]_ang,
  // the angular momentum of the velocity −K_q Δq that would take the robot to its placed
  // reference (Δq: base pose and joints against the reference's). The postural task acts in
  // the null space of the contacts and of the momentum, so without this term nothing brings
  // back the whole-body motions that change the angular momentum (the trunk pitching over the
  // hips, the elbows folding to keep the hands on the box): they are only damped, and drift.
  // 0 is the paper's controller (L_des,ang = 0); it needs an angular K_d of the same order.
  double robot_posture_momentum_gain = scenario::defaults::robot_posture_momentum_gain[0];  // 1/s

  // Object pose PD (position, then orientation through sk(R R_desᵀ)ᵛ).
  Vector6d object_kp = parameter_defaults::vector<6>(scenario::defaults::object_pose_kp);
  Vector6d object_kd = parameter_defaults::vector<6>(scenario::defaults::object_pose_kd);

  // Robot postural task in the null space of the contact constraints.
  double postural_kp = scenario::defaults::robot_postural_kp[0];
  double postural_kd = scenario::defaults::robot_postural_kd[0];

  // QP cost: W_tau per agent, the shoe-wrench regularisation, and a Tikhonov term that
  // keeps the Hessian strictly convex.
  double torque_weight_robot = scenario::defaults::torque_weight_robot[0];
  double torque_weight_human = scenario::defaults::torque_weight_human[0];
  double human_foot_wrench_weight = scenario::defaults::human_foot_wrench_weight[0];
  double wrench_regularization = scenario::defaults::wrench_regularization[0];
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
  double advancement_gain = scenario::defaults::advancement_gain[0];          // K_track
  double advancement_max_step = scenario::defaults::advancement_max_step[0];  // largest change of psi in one tick
  // After the supervisor held the references, psi catches up with the person at most this
  // fast (1/s; the lift's sweep of 16 takes 3 s, 10/s at its fastest).
  double advancement_catch_up_rate = 10.0;
  // No reference joint faster than this fraction of its speed limit (S::Robot's velocity).
  double reference_speed_fraction = scenario::defaults::reference_speed_fraction[0];
  // The supervisor's controlled lowering: psi to 0 along a minimum-jerk profile over this
  // time for the whole path (s; proportionally less from lower).
  double lowering_time = scenario::defaults::lowering_time[0];
  int n_postures = 0;                   // n_ref + 1 reference postures
  std::array<RobotJoints, kMaxPostures> postures{};
  // Robot hand (contact index) that follows which human hand (contact index).
  std::array<std::array<int, 2>, 2> hand_pairs{{{-1, -1}, {-1, -1}}};

  // The supervisor's ladder (safety/supervisor.hpp) inside the tick. When the QP fails,
  // first the simpler problem: the same cones (every wrench physically possible) and the
  // tasks' equalities moved into the cost with this weight against the torque terms'
  // (0: off), so that the tick still has torques that keep the contacts, balancing as well
  // as the feet allow. When that fails too: the last torques for qp_failure_hold_ticks,
  // then zero.
  double relaxed_task_weight = scenario::defaults::relaxed_task_weight[0];
  int qp_failure_hold_ticks = static_cast<int>(scenario::defaults::qp_failure_hold_ticks[0]);
  // With the person's grasps released (the supervisor's hold_alone): the weight that drives
  // their wrenches to zero in the cost, against the torque terms' (1e3 left 13 N on the
  // person's hands).
  double released_grasp_weight = 1e6;
};

}  // namespace ergolift::control
