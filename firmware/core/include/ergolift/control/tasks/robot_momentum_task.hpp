#pragma once
// The robot's centroidal momentum task (paper, Section IV): six rows of A f = b,
//   Σ_k G_X^{C_k} f_k = L̇* − [m g; 0],   L̇* = −K_d (L − L_des)
// (no L̇_des feed-forward), with the momentum reference taken from the placed posture
// reference: its CoM through the linear part, and with a posture momentum gain its whole
// posture through the angular part (ControllerParameters documents both).
#include <array>
#include <cstddef>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/control/agent_dynamics.hpp"
#include "ergolift/control/coupled_sizes.hpp"
#include "ergolift/control/tasks/wrench_transport.hpp"
#include "ergolift/rbd/algorithms.hpp"
#include "ergolift/spatial/skew.hpp"

namespace ergolift::control::tasks {

// The posture reference at this tick, placed in the world (the controller places it).
template <class Robot>
struct RobotMomentumReference {
  Eigen::Isometry3d X_IB;                                // its base pose
  Eigen::Matrix<double, Robot::n_joints, 1> s;           // its joint positions
  Eigen::Vector3d p_IG = Eigen::Vector3d::Zero();        // its CoM
  Eigen::Vector3d v_IG = Eigen::Vector3d::Zero();        // its CoM's rate over the last tick
};

struct RobotMomentumGains {
  Vector6d K_d;             // momentum feedback, linear then angular (1/s)
  Eigen::Vector3d K_G;      // CoM feedback inside the linear momentum reference (1/s)
  double K_posture = 0.0;   // posture feedback inside the angular momentum reference (1/s)
};

// Writes the six rows (A_rows: 6 × n_wrench, b_rows: 6) of the robot's contacts `contacts`
// (their global indices, in the order of robot.X_IC) and returns the momentum error
// L − L_des. g_I is the gravity acceleration. robot is not const: the momentum algorithms
// use its workspace as scratch.
// Always inlined into CollaborativeController::assemble_tasks: the arithmetic, including
// which products and sums are contracted into FMAs under -march=native, is then that of
// the same expressions written there (a solve's results do not depend on the split).
template <class Robot, int NC, std::size_t NR, class RowsA, class RowsB>
[[gnu::always_inline]] inline Vector6d robot_momentum(AgentDynamics<Robot, NC>& robot, const rbd::Configuration<Robot>& q,
                        const rbd::Velocity<Robot>& nu, const RobotMomentumReference<Robot>& ref,
                        const RobotMomentumGains& gains, const std::array<int, NR>& contacts,
                        const Eigen::Vector3d& g_I, RowsA&& A_rows, RowsB&& b_rows) noexcept {
  const Eigen::Vector3d p_IG = rbd::center_of_mass<Robot>(robot.ws);
  const Vector6d L_G = rbd::centroidal_momentum<Robot>(robot.ws, nu);
  Vector6d L_G_des = Vector6d::Zero();
  L_G_des.template head<3>() =
      Robot::total_mass * (ref.v_IG + gains.K_G.cwiseProduct(ref.p_IG - p_IG));
  if (gains.K_posture > 0.0) {
    // The angular momentum of the velocity −K_posture Δq that would take the robot to the
    // reference; Δq = q − q_ref in the mixed velocity's coordinates.
    rbd::Velocity<Robot> dq;
    dq.template head<3>() = q.p_IB - ref.X_IB.translation();
    dq.template segment<3>(3) = spatial::vee(q.R_IB * ref.X_IB.linear().transpose());
    dq.template tail<Robot::n_joints>() = q.s - ref.s;
    L_G_des.template tail<3>() = -gains.K_posture *
                                 rbd::centroidal_momentum<Robot>(robot.ws, dq).template tail<3>();
  }
  const Vector6d Ldot_star = -gains.K_d.cwiseProduct(L_G - L_G_des);
  for (std::size_t k = 0; k < NR; ++k)
    A_rows.template block<6, 6>(0, 6 * contacts[k]) =
        wrench_transport(robot.X_IC[k].translation(), p_IG);
  b_rows = Ldot_star;
  b_rows.template head<3>() -= Robot::total_mass * g_I;
  return L_G - L_G_des;
}

}  // namespace ergolift::control::tasks
