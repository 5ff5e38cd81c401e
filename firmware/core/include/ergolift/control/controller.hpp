#pragma once
// The collaborative controller (paper, Sections III and IV): one tick advances the robot's
// trajectory with the person's hands, sets up the force tasks and contact cones of the
// coupled robot-person-object system, and solves one QP whose variable is the contact
// wrench vector f and whose cost is the weighted torque norm of the task-space inverse
// coupled dynamics plus the regularisation of the person's foot wrenches toward the
// shoes' measurements. The robot's torques follow from f*.
//
// Lifecycle: configure() (checks and copies the parameters) → activate(inputs) (captures
// the offsets the tasks hold constant) → tick(inputs, outputs) at every period →
// deactivate(). tick() allocates nothing, throws nothing, does no I/O, takes no lock.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "ergolift/control/agent_dynamics.hpp"
#include "ergolift/control/contact_cone.hpp"
#include "ergolift/control/coupled_sizes.hpp"
#include "ergolift/control/inverse_dynamics.hpp"
#include "ergolift/control/io.hpp"
#include "ergolift/control/parameters.hpp"
#include "ergolift/control/tasks/human_momentum_task.hpp"
#include "ergolift/control/tasks/object_pose_task.hpp"
#include "ergolift/control/tasks/robot_momentum_task.hpp"
#include "ergolift/control/trajectory_advancement.hpp"
#include "ergolift/qp/dense_qp_solver.hpp"
#include "ergolift/rbd/algorithms.hpp"
#include "ergolift/safety/realtime_scope.hpp"
#include "ergolift/spatial/skew.hpp"

namespace ergolift::control {

// A monotonic clock in nanoseconds, supplied by the platform (the core makes no OS call).
using ClockFunction = std::uint64_t (*)() noexcept;

template <class S>
class CollaborativeController {
 public:
  using Sizes = CoupledSizes<S>;
  using Robot = typename Sizes::Robot;
  using Human = typename Sizes::Human;
  using Object = typename Sizes::Object;
  static constexpr int nc = Sizes::n_contacts;
  static constexpr int nf = Sizes::n_wrench;
  static constexpr int ncR = Sizes::n_contacts_robot;
  static constexpr int ncH = Sizes::n_contacts_human;
  static constexpr int njR = Sizes::nj_robot;
  static constexpr int njH = Sizes::nj_human;
  using Inputs = ControllerInputs<S>;
  using Outputs = ControllerOutputs<S>;
  using Parameters = ControllerParameters<S>;
  using Solver = qp::DenseQpSolver<nf, Sizes::n_equalities, Sizes::n_inequalities>;
  using RobotJoints = Eigen::Matrix<double, njR, 1>;
  using RobotTorqueMap = AgentTorqueMap<Robot, ncR, nc, Sizes::n_reaching_robot>;
  using HumanTorqueMap = AgentTorqueMap<Human, ncH, nc, Sizes::n_reaching_human>;

  ControllerStatus configure(const Parameters& p, ClockFunction clock = nullptr) noexcept;

  // Captures what the tasks keep constant: the offsets between the robot's and the
  // person's hands, the object's offset from the person's hands and its orientation, and
  // the foot that anchors the reference postures. psi starts at `psi0`.
  ControllerStatus activate(const Inputs& in, double psi0 = 0.0) noexcept;

  void deactivate() noexcept { active_ = false; }
  // The references held where they are (psi frozen: the robot keeps its posture with the
  // box while the person moves), as the supervisor's hold and safe hold ask; off: they follow
  // the person again.
  void hold_references(bool hold) noexcept { hold_references_ = hold; }
  bool references_held() const noexcept { return hold_references_; }
  // The person's grasps out of the problem (the supervisor's hold_alone: the person let go):
  // their wrenches driven to zero with no compression asked, the robot holding the box alone
  // where it was when they let go. Off: the person's hands carry it again.
  void release_person_grasps(bool release) noexcept {
    if (release && !grasps_released_) {
      p_object_held_ = p_object_des_last_;
      p_pivot_held_ = p_pivot_last_;
    }
    grasps_released_ = release;
  }
  bool person_grasps_released() const noexcept { return grasps_released_; }
  // The references and the box's desired pose following the robot's own hands and the box
  // where they are (psi advanced toward the measured hands; the box's pose error zero): the
  // robot yields to whoever moves the box, as the supervisor's safe hold and fault ask when
  // the person's data cannot be trusted or a drive is lost. Overrides hold_references().
  void follow_own_hands(bool follow) noexcept { follow_own_hands_ = follow; }
  bool follows_own_hands() const noexcept { return follow_own_hands_; }
  // The supervisor's controlled lowering: psi down to the lowest reference posture along a
  // minimum-jerk profile (TrajectoryAdvancement::lower, `lowering_time`), the box's desired
  // pose following the robot's own hands; once begun it does not end, and once down the
  // references follow the robot's own hands (follow_own_hands) from there.
  void lower_references(bool lower) noexcept { lower_ = lower_ || lower; }
  bool lowered() const noexcept { return advancement_.lowered(); }
  // The next solve starts cold (without the last tick's active set).
  void drop_warm_start() noexcept { warm_ = false; }
  bool active() const noexcept { return active_; }
  const Parameters& parameters() const noexcept { return p_; }
  Solver& solver() noexcept { return solver_; }

  TickStatus tick(const Inputs& in, Outputs& out) noexcept ERGOLIFT_NONBLOCKING;

  // The QP of the last tick (for dumps and tests).
  const typename Solver::ProblemType& problem() const noexcept { return problem_; }
  const typename Solver::ResultType& result() const noexcept { return result_; }
  // τ = T f + t of the last tick, per agent.
  const RobotTorqueMap& robot_torque_map() const noexcept { return torque_robot_; }
  const HumanTorqueMap& human_torque_map() const noexcept { return torque_human_; }
  const AgentDynamics<Robot, ncR>& robot_dynamics() const noexcept { return robot_; }
  const AgentDynamics<Human, ncH>& human_dynamics() const noexcept { return human_; }
  const ObjectDynamics<Object, nc>& object_dynamics() const noexcept { return obj_; }

 private:
  std::uint64_t now() const noexcept { return clock_ ? clock_() : 0; }

  TickStatus fail(Outputs& out, TickStatus status) noexcept {
    warm_ = false;
    ++failed_ticks_;
    out.tau_robot = failed_ticks_ <= p_.qp_failure_hold_ticks ? last_tau_ : RobotJoints::Zero();
    out.failed_ticks = failed_ticks_;
    return out.status = status;
  }

  static bool valid(const Parameters& p) noexcept {
    bool ok = p.period > 0.0 && p.n_postures >= 1 && p.n_postures <= kMaxPostures &&
              p.robot_posture_momentum_gain >= 0.0 &&
              p.torque_weight_robot >= 0.0 && p.torque_weight_human >= 0.0 &&
              p.human_foot_wrench_weight >= 0.0 && p.wrench_regularization > 0.0 &&
              p.pinv_damping > 0.0 && p.qp_failure_hold_ticks >= 0 && p.released_grasp_weight >= 0.0 &&
              p.relaxed_task_weight >= 0.0 && p.reference_speed_fraction > 0.0;
    for (const auto& c : p.cones)
      ok = ok && c.friction > 0.0 && c.torsional_friction >= 0.0 && c.min_normal_force >= 0.0 &&
           c.x_min < c.x_max && c.y_min < c.y_max;
    for (const auto& pair : p.hand_pairs)
      ok = ok && ((pair[0] < 0 && pair[1] < 0) ||
                  (pair[0] >= 0 && pair[0] < nc && pair[1] >= 0 && pair[1] < nc &&
                   S::contacts[pair[0]].agent == Agent::robot &&
                   S::contacts[pair[1]].agent == Agent::human));
    return ok && p.hand_pairs[0][0] >= 0;
  }

  static bool finite(const Inputs& in) noexcept {
    return in.q_robot.p_IB.allFinite() && in.q_robot.R_IB.allFinite() &&
           in.q_robot.s.allFinite() && in.nu_robot.allFinite() && in.q_human.p_IB.allFinite() &&
           in.q_human.R_IB.allFinite() && in.q_human.s.allFinite() && in.nu_human.allFinite() &&
           in.shoe_wrenches.allFinite() && in.human_momentum_rate.allFinite() &&
           in.q_object.p_IB.allFinite() && in.q_object.R_IB.allFinite() &&
           in.nu_object.allFinite();
  }

  bool update_dynamics(const Inputs& in) noexcept;

  // The position of contact i's frame (robot or human).
  Eigen::Vector3d contact_position(int i) const noexcept {
    const auto& c = S::contacts[i];
    return c.agent == Agent::robot ? robot_.X_IC[local_index(i)].translation()
                                   : human_.X_IC[local_index(i)].translation();
  }
  static constexpr int local_index(int i) noexcept {
    int k = 0;
    for (int j = 0; j < i; ++j) k += S::contacts[j].agent == S::contacts[i].agent ? 1 : 0;
    return k;
  }

  Eigen::Vector3d human_hands_midpoint() const noexcept {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int k = 0; k < ncH; ++k)
      if (is_grasp_[Sizes::human_contacts[k]]) {
        sum += human_.X_IC[k].translation();
        ++n;
      }
    return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d(human_.ws.p_IB[0]);
  }

  // The midpoint of the handles the robot holds: the pivot of a box that hangs from its
  // point holds.
  Eigen::Vector3d robot_handles_midpoint() const noexcept {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int k = 0; k < ncR; ++k) {
      const int i = Sizes::robot_contacts[k];
      if (is_grasp_[i]) {
        sum += obj_.X_IH[i].translation();
        ++n;
      }
    }
    return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d(obj_.ws.p_IB[0]);
  }

  Eigen::Vector3d human_hands_velocity() const noexcept {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int k = 0; k < ncH; ++k)
      if (is_grasp_[Sizes::human_contacts[k]]) {
        sum += human_.J.template block<3, Human::nv>(6 * k, 0) * nu_human_;
        ++n;
      }
    return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Zero();
  }

  // The reference posture at psi placed with the anchor foot at its captured pose
  // (Assumption 1 of the paper: one foot keeps its pose across the references): forward
  // kinematics into ws_reference_, and the base pose. The CoM and hands below read it.
  Eigen::Isometry3d place_reference(double psi) noexcept;
  Eigen::Vector3d reference_com(const Eigen::Isometry3d& X_IB) const noexcept {
    return X_IB * rbd::center_of_mass<Robot>(ws_reference_);
  }
  // The robot hands of the hand pairs (3 rows each) in the placed reference.
  Eigen::Matrix<double, 6, 1> reference_hands(const Eigen::Isometry3d& X_IB) const noexcept;

  // Trajectory advancement: psi follows the person's hands with the robot's hands.
  void advance(Outputs& out) noexcept;

  // Cost: Σ_a w_a ‖T_a f + t_a‖² + w_f ‖f_feet,H − f̂‖² + ε ‖f‖².
  void assemble_cost(const Inputs& in) noexcept;

  // Force tasks A f = b* (control/tasks/): the first rows of each task's six.
  static constexpr int kRobotMomentumRow = 0;
  static constexpr int kHumanMomentumRow = 6;
  static constexpr int kObjectPoseRow = 12;
  static_assert(kObjectPoseRow + 6 == Sizes::n_equalities, "three tasks of six rows");
  void assemble_tasks(const Inputs& in, Outputs& out) noexcept;

  // One cone per contact, rotated into the inertial frame: for a foot the sole frame; for
  // a grasp the handle frame turned so that z points out of the object into the hand.
  void assemble_cones() noexcept;

  static constexpr int first_robot_foot() noexcept {
    for (int k = 0; k < ncR; ++k)
      if (S::contacts[Sizes::robot_contacts[k]].kind == ContactKind::foot) return k;
    return 0;
  }

  Parameters p_{};
  ClockFunction clock_ = nullptr;
  bool configured_ = false;
  bool active_ = false;
  bool hold_references_ = false;
  bool grasps_released_ = false;
  bool follow_own_hands_ = false;
  bool lower_ = false;
  Eigen::Vector3d p_object_des_last_ = Eigen::Vector3d::Zero(), p_object_held_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_pivot_last_ = Eigen::Vector3d::Zero(), p_pivot_held_ = Eigen::Vector3d::Zero();
  bool warm_ = false;
  int failed_ticks_ = 0;
  static constexpr int anchor_k_ = first_robot_foot();

  std::array<ConeMatrix, nc> cone_C_{};
  std::array<ConeVector, nc> cone_d_{};
  std::array<bool, nc> is_grasp_{};
  std::array<int, nc> handle_frame_{};
  std::array<bool, ncR> point_robot_{};  // per agent contact: a point grasp
  std::array<bool, ncH> point_human_{};
  std::array<int, ncR> robot_frames_{};
  std::array<int, ncH> human_frames_{};

  AgentDynamics<Robot, ncR> robot_;
  AgentDynamics<Human, ncH> human_;
  ObjectDynamics<Object, nc> obj_;
  ObjectAcceleration<Object, nc> obj_acc_;
  RobotTorqueMap torque_robot_;
  HumanTorqueMap torque_human_;
  rbd::Workspace<Robot> ws_reference_;
  TrajectoryAdvancement<njR, kMaxPostures, 6> advancement_;

  rbd::Velocity<Robot> nu_robot_;
  rbd::Velocity<Human> nu_human_;
  RobotJoints s_robot_, s_des_, s_dot_des_;
  Eigen::Matrix<double, njR, 1> tau0_robot_;
  Eigen::Matrix<double, njH, 1> tau0_human_;
  RobotJoints last_tau_ = RobotJoints::Zero();

  std::array<Eigen::Vector3d, 2> hand_offset_{};
  Eigen::Vector3d p_object_offset_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_object_des_ = Eigen::Matrix3d::Identity();
  Eigen::Isometry3d X_I_anchor_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d p_com_des_prev_ = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> p_hands_ref_ = Eigen::Matrix<double, 6, 1>::Zero();  // at psi

  typename Solver::ProblemType problem_;
  typename Solver::ResultType result_;
  typename Solver::ProblemType relaxed_;  // the simpler problem of a failed tick
  Solver solver_;

  bool solve_relaxed() noexcept;
  void torques_from(const typename Solver::ResultType& r, Outputs& out) noexcept;
};

// The member functions are defined outside the class so that they are not implicitly
// inline: a translation unit that sees `extern template` (ergolift/gen/<name>/controller.hpp)
// does not instantiate them again.

template <class S>
ControllerStatus CollaborativeController<S>::configure(const Parameters& p, ClockFunction clock) noexcept {
  configured_ = false;
  active_ = false;
  if (!valid(p)) return ControllerStatus::bad_parameters;
  p_ = p;
  clock_ = clock;
  if (!advancement_.configure(p.postures, p.n_postures, p.advancement_gain,
                              p.advancement_max_step, p.advancement_catch_up_rate))
    return ControllerStatus::bad_parameters;
  {
    RobotJoints v_max;
    for (int j = 0; j < njR; ++j) {
      const double v = Robot::joint_limits[j].velocity;
      v_max(j) = v > 0.0 && std::isfinite(v) ? p.reference_speed_fraction * v
                                             : std::numeric_limits<double>::infinity();
    }
    if (!advancement_.limit_joint_speeds(v_max)) return ControllerStatus::bad_parameters;
  }
  for (int i = 0; i < nc; ++i) {
    contact_cone(p.cones[i], cone_C_[i], cone_d_[i]);
    const auto& c = S::contacts[i];
    is_grasp_[i] = c.kind == ContactKind::grasp;
    handle_frame_[i] = is_grasp_[i] ? c.object_frame : -1;
  }
  // The constant structure of the QP: everything the ticks do not write.
  problem_.A_eq.setZero();
  problem_.A.setZero();
  problem_.l.setConstant(-std::numeric_limits<double>::infinity());
  problem_.lx.setConstant(-std::numeric_limits<double>::infinity());
  problem_.ux.setConstant(std::numeric_limits<double>::infinity());
  relaxed_.A_eq.setZero();
  relaxed_.b_eq.setZero();
  // A point grasp transmits no moment: its moment variables are held at zero.
  for (int i = 0; i < nc; ++i)
    if (p.point_grasp[i])
      for (int j = 3; j < 6; ++j) problem_.lx(6 * i + j) = problem_.ux(6 * i + j) = 0.0;
  for (int k = 0; k < ncR; ++k) point_robot_[k] = p.point_grasp[Sizes::robot_contacts[k]];
  for (int k = 0; k < ncH; ++k) point_human_[k] = p.point_grasp[Sizes::human_contacts[k]];
  for (int k = 0; k < ncR; ++k) robot_frames_[k] = S::contacts[Sizes::robot_contacts[k]].frame;
  for (int k = 0; k < ncH; ++k) human_frames_[k] = S::contacts[Sizes::human_contacts[k]].frame;
  configured_ = true;
  return ControllerStatus::ok;
}

template <class S>
ControllerStatus CollaborativeController<S>::activate(const Inputs& in, double psi0) noexcept {
  if (!configured_) return ControllerStatus::not_configured;
  if (!finite(in) || !update_dynamics(in)) return ControllerStatus::invalid_state;
  advancement_.reset(psi0);
  lower_ = false;
  p_object_offset_ = obj_.ws.p_IB[0] - human_hands_midpoint();
  R_object_des_ = in.q_object.R_IB;
  // The anchor foot: the robot's first foot contact keeps its pose in the references.
  X_I_anchor_ = robot_.X_IC[anchor_k_];
  const Eigen::Isometry3d X_IB_ref = place_reference(advancement_.psi());
  p_com_des_prev_ = reference_com(X_IB_ref);
  // The offsets from the person's hands to the reference's hands, so that psi0 is where
  // the advancement starts at rest.
  p_hands_ref_ = reference_hands(X_IB_ref);
  for (int h = 0; h < 2; ++h) {
    const auto [r, m] = p_.hand_pairs[h];
    if (r < 0) continue;
    hand_offset_[h] = p_hands_ref_.template segment<3>(3 * h) - contact_position(m);
  }
  last_tau_.setZero();
  failed_ticks_ = 0;
  warm_ = false;
  active_ = true;
  return ControllerStatus::ok;
}

template <class S>
TickStatus CollaborativeController<S>::tick(const Inputs& in,
                                            Outputs& out) noexcept ERGOLIFT_NONBLOCKING {
  const safety::RealtimeScope realtime;
  const std::uint64_t t0 = now();
  if (!active_) return out.status = TickStatus::not_active;
  if (!finite(in) || !update_dynamics(in)) return fail(out, TickStatus::invalid_input);
  const std::uint64_t t1 = now();

  advance(out);
  assemble_cost(in);
  assemble_tasks(in, out);
  assemble_cones();
  const std::uint64_t t2 = now();

  const qp::QpStatus status =
      warm_ ? solver_.solve(problem_, result_.active_set, result_) : solver_.solve(problem_, result_);
  const std::uint64_t t3 = now();
  out.qp_status = status;
  out.qp_iterations = result_.iterations;
  out.qp_objective = result_.objective;
  if (status == qp::QpStatus::optimal) {
    warm_ = true;
    failed_ticks_ = 0;
    torques_from(result_, out);
    out.status = TickStatus::ok;
  } else if (p_.relaxed_task_weight > 0.0 && solve_relaxed()) {
    warm_ = false;
    failed_ticks_ = 0;
    torques_from(result_, out);
    out.status = TickStatus::qp_relaxed;
  } else {
    warm_ = false;
    ++failed_ticks_;
    if (failed_ticks_ <= p_.qp_failure_hold_ticks) {
      out.tau_robot = last_tau_;
      out.status = TickStatus::qp_failed_holding;
    } else {
      out.tau_robot.setZero();
      out.status = TickStatus::qp_failed;
    }
  }
  out.failed_ticks = failed_ticks_;
  out.timings.dynamics_ns = t1 - t0;
  out.timings.assembly_ns = t2 - t1;
  out.timings.qp_ns = t3 - t2;
  out.timings.total_ns = now() - t0;
  return out.status;
}

// The simpler problem: min ½fᵀHf + gᵀf + ½w‖A_eq f − b_eq‖² within the same cones and
// bounds. Its feasible set is the cones' (each non-empty), so only a numerical failure of the
// solver makes it fail.
template <class S>
bool CollaborativeController<S>::solve_relaxed() noexcept {
  const double w = p_.relaxed_task_weight;
  relaxed_.H = problem_.H;
  relaxed_.H.noalias() += w * problem_.A_eq.transpose() * problem_.A_eq;
  relaxed_.g = problem_.g;
  relaxed_.g.noalias() -= w * problem_.A_eq.transpose() * problem_.b_eq;
  relaxed_.A = problem_.A;
  relaxed_.l = problem_.l;
  relaxed_.u = problem_.u;
  relaxed_.lx = problem_.lx;
  relaxed_.ux = problem_.ux;
  return solver_.solve(relaxed_, result_) == qp::QpStatus::optimal;
}

template <class S>
void CollaborativeController<S>::torques_from(const typename Solver::ResultType& r, Outputs& out) noexcept {
  out.wrenches = r.x;
  out.tau_robot.noalias() = torque_robot_.T * r.x;
  out.tau_robot += torque_robot_.t;
  out.tau_human.noalias() = torque_human_.T * r.x;
  out.tau_human += torque_human_.t;
  last_tau_ = out.tau_robot;
}

template <class S>
bool CollaborativeController<S>::update_dynamics(const Inputs& in) noexcept {
  nu_robot_ = in.nu_robot;
  nu_human_ = in.nu_human;
  s_robot_ = in.q_robot.s;
  return robot_.update(in.q_robot, in.nu_robot, robot_frames_) &&
         human_.update(in.q_human, in.nu_human, human_frames_) &&
         obj_.update(in.q_object, in.nu_object, handle_frame_);
}

template <class S>
Eigen::Isometry3d CollaborativeController<S>::place_reference(double psi) noexcept {
  rbd::Configuration<Robot> q;
  q.s = advancement_.desired(psi);
  rbd::forward_kinematics<Robot>(q, ws_reference_);
  const Eigen::Isometry3d X_B_anchor =
      rbd::frame_pose<Robot>(ws_reference_, robot_frames_[anchor_k_]);
  return X_I_anchor_ * X_B_anchor.inverse();
}

template <class S>
Eigen::Matrix<double, 6, 1> CollaborativeController<S>::reference_hands(
    const Eigen::Isometry3d& X_IB) const noexcept {
  Eigen::Matrix<double, 6, 1> p = Eigen::Matrix<double, 6, 1>::Zero();
  for (int h = 0; h < 2; ++h) {
    const int r = p_.hand_pairs[h][0];
    if (r < 0) continue;
    p.template segment<3>(3 * h) =
        X_IB * rbd::frame_pose<Robot>(ws_reference_, robot_frames_[local_index(r)]).translation();
  }
  return p;
}

template <class S>
void CollaborativeController<S>::advance(Outputs& out) noexcept {
  // The hands along the reference path: p(psi) and its tangent a = dp/dpsi. The path is
  // linear in s on each segment, so a one-sided difference inside the segment is its
  // derivative up to O(h) (h = 1e-6 of a segment: rounding 1e-10 m, curvature below that).
  const double psi = advancement_.psi();
  const int seg = advancement_.segment(psi);
  constexpr double h = 1e-6;
  const double psi_b = psi + h <= seg + 1 ? psi + h : psi - h;
  // p(psi) was placed when psi was last set (activate() or the last assemble_tasks()).
  const Eigen::Matrix<double, 6, 1>& p = p_hands_ref_;
  const Eigen::Matrix<double, 6, 1> p_b = reference_hands(place_reference(psi_b));
  const Eigen::Matrix<double, 6, 1> a = (p_b - p) / (psi_b - psi);
  Eigen::Matrix<double, 6, 1> p_des = p, p_dot_des = Eigen::Matrix<double, 6, 1>::Zero();
  for (int hp = 0; hp < 2; ++hp) {
    const auto [r, m] = p_.hand_pairs[hp];
    if (r < 0) continue;
    if (follow_own_hands_) {
      const int kr = local_index(r);
      p_des.template segment<3>(3 * hp) = robot_.X_IC[kr].translation();
      p_dot_des.template segment<3>(3 * hp) = robot_.J.template block<3, Robot::nv>(6 * kr, 0) * nu_robot_;
      continue;
    }
    const int km = local_index(m);
    p_des.template segment<3>(3 * hp) = human_.X_IC[km].translation() + hand_offset_[hp];
    p_dot_des.template segment<3>(3 * hp) =
        human_.J.template block<3, Human::nv>(6 * km, 0) * nu_human_;
  }
  // Lowered, the robot yields again (psi toward its own hands, as in safe hold): a person
  // who lifts the box afterwards is not fought from the lowest posture.
  if (lower_ && !advancement_.lowered()) advancement_.lower(p_.lowering_time, p_.period);
  else if (hold_references_ && !follow_own_hands_) advancement_.hold();
  else advancement_.step(a, p, p_des, p_dot_des, p_.period);
  s_des_ = advancement_.desired(advancement_.psi());
  s_dot_des_ = advancement_.desired_rate();
  out.psi = advancement_.psi();
  out.psi_dot = advancement_.psi_dot();
  out.s_des = s_des_;
}

template <class S>
void CollaborativeController<S>::assemble_cost(const Inputs& in) noexcept {
  obj_acc_.update(obj_, is_grasp_);
  // The robot's postural task asks for the joint accelerations s̈_0 = −K_p (s − s_des)
  // − K_d (ṡ − ṡ_des), and the torque map realises them dynamically consistently
  // (AgentTorqueMap with M̄ = M_ss − M_sb M_bb⁻¹ M_bs): of the accelerations the contacts
  // allow, the null space gives the M̄-closest to s̈_0 (Gauss's least constraint), and the
  // wrenches f cannot change them. The paper's form (τ_0 = h_s − J_sᵀ f − feedback, a
  // Euclidean Λ†) lost the simulated grip within 0.1 s of the hold with the feedback
  // unweighted; weighted by M̄ it lifted as this form does, but in the simulated up-and-down
  // motion the robot's CoP reached the edge of its feet (3 µm inside, against 28 mm with
  // this form). Nava et al. (2016), which the paper cites for this task, show that the zero
  // dynamics of the unweighted task can be unstable.
  const RobotJoints e = p_.postural_kp * (s_robot_ - s_des_) +
                        p_.postural_kd * (nu_robot_.template tail<njR>() - s_dot_des_);
  const auto& M = robot_.M;
  const Eigen::Matrix<double, 6, njR> Mbs = M.template topRightCorner<6, njR>();
  Eigen::Matrix<double, njR, njR> M_bar = M.template bottomRightCorner<njR, njR>();
  const Eigen::Matrix<double, 6, 6> Mbb = M.template topLeftCorner<6, 6>();
  M_bar.noalias() -= Mbs.transpose() * Mbb.llt().solve(Mbs);
  const RobotJoints s_ddot_0 = -e;
  tau0_robot_.noalias() = M_bar * (robot_.Minv_h.template tail<njR>() + s_ddot_0);
  tau0_human_ = human_.h.template tail<njH>();  // gravity compensation model
  torque_robot_.update(robot_, Sizes::robot_contacts, Sizes::reaching_robot, obj_.J_handle,
                       obj_.Jdot_nu_handle,
                       obj_acc_.P, obj_acc_.p, tau0_robot_, p_.pinv_damping, point_robot_, &M_bar);
  torque_human_.update(human_, Sizes::human_contacts, Sizes::reaching_human, obj_.J_handle,
                       obj_.Jdot_nu_handle,
                       obj_acc_.P, obj_acc_.p, tau0_human_, p_.pinv_damping, point_human_);

  auto& H = problem_.H;
  auto& g = problem_.g;
  H.setZero();
  g.setZero();
  torque_robot_.add_torque_cost(p_.torque_weight_robot, H, g);
  torque_human_.add_torque_cost(p_.torque_weight_human, H, g);
  int shoe = 0;
  for (int k = 0; k < ncH; ++k) {
    const int i = Sizes::human_contacts[k];
    if (is_grasp_[i]) continue;
    H.template block<6, 6>(6 * i, 6 * i).diagonal().array() += p_.human_foot_wrench_weight;
    g.template segment<6>(6 * i) -=
        p_.human_foot_wrench_weight * in.shoe_wrenches.template segment<6>(6 * shoe);
    ++shoe;
  }
  if (grasps_released_)
    for (int k = 0; k < ncH; ++k) {
      const int i = Sizes::human_contacts[k];
      if (is_grasp_[i]) H.template block<6, 6>(6 * i, 6 * i).diagonal().array() += p_.released_grasp_weight;
    }
  H.diagonal().array() += p_.wrench_regularization;
}

template <class S>
void CollaborativeController<S>::assemble_tasks(const Inputs& in, Outputs& out) noexcept {
  auto& A = problem_.A_eq;  // the blocks the tasks write are the only non-zeros (configure())
  auto& b = problem_.b_eq;
  const Eigen::Vector3d g_I = Eigen::Map<const Eigen::Vector3d>(Robot::gravity.data());

  // Robot: the momentum reference follows the posture reference at psi, placed on the
  // anchor foot; its CoM rate is the difference from the last tick's.
  tasks::RobotMomentumReference<Robot> reference;
  reference.X_IB = place_reference(advancement_.psi());
  reference.s = s_des_;
  reference.p_IG = reference_com(reference.X_IB);
  p_hands_ref_ = reference_hands(reference.X_IB);  // the next tick's p(psi)
  reference.v_IG = (reference.p_IG - p_com_des_prev_) / p_.period;
  p_com_des_prev_ = reference.p_IG;
  const tasks::RobotMomentumGains robot_gains{p_.robot_momentum_gain, p_.robot_com_gain,
                                              p_.robot_posture_momentum_gain};
  out.robot_momentum_error = tasks::robot_momentum(
      robot_, in.q_robot, nu_robot_, reference, robot_gains, Sizes::robot_contacts, g_I,
      A.template middleRows<6>(kRobotMomentumRow), b.template segment<6>(kRobotMomentumRow));
  out.p_com_des = reference.p_IG;

  // Person: the measured momentum rate, no feedback.
  tasks::human_momentum(human_, in.human_momentum_rate, Sizes::human_contacts, g_I,
                        A.template middleRows<6>(kHumanMomentumRow),
                        b.template segment<6>(kHumanMomentumRow));
  // A person who let go is no longer coupled to the box and the robot: their momentum
  // says nothing the robot's torques depend on, and held as an equality with their hands'
  // wrenches at zero it can admit no wrench within their feet's cones (a person leaning on
  // the box when they let go). The rows become 0 = 0.
  if (grasps_released_) {
    A.template middleRows<6>(kHumanMomentumRow).setZero();
    b.template segment<6>(kHumanMomentumRow).setZero();
  }

  // Object: toward the pose the person's hands carry it to, orientation held.
  // Released: held where it was when the person let go.
  // Following its own hands: where the box is (no pose error to push against).
  const Eigen::Vector3d p_IO_des =
      grasps_released_ ? p_object_held_
      : follow_own_hands_ ? Eigen::Vector3d(in.q_object.p_IB)
                          : Eigen::Vector3d(human_hands_midpoint() + p_object_offset_);
  const Eigen::Vector3d v_IO_des = grasps_released_ ? Eigen::Vector3d::Zero()
                                   : follow_own_hands_ ? Eigen::Vector3d(in.nu_object.template head<3>())
                                                       : human_hands_velocity();
  p_object_des_last_ = p_IO_des;
  out.reference_discrepancy = (human_hands_midpoint() + p_object_offset_ - in.q_object.p_IB).norm();
  {
    const Eigen::Vector3d z = in.q_object.R_IB.col(2), z_held = R_object_des_.col(2);
    out.object_tilt = std::atan2(z.cross(z_held).norm(), z.dot(z_held));
  }
  const tasks::ObjectPoseGains object_gains{p_.object_kp, p_.object_kd};
  const tasks::ObjectPoseErrors e = tasks::object_pose(
      obj_, in.q_object.R_IB, in.nu_object, p_IO_des, v_IO_des, R_object_des_,
      object_gains, is_grasp_, g_I, A.template middleRows<6>(kObjectPoseRow),
      b.template segment<6>(kObjectPoseRow));
  // Released: the robot's grasps hold the handles at points (the scenario's `hold: point`),
  // which cannot turn the box about the line between them: it swings from the robot's hands.
  // The orientation rows become 0 = 0, and the position rows hold that line's midpoint (the
  // pivot P) where it was when the person let go, with the box's position gains:
  //   a_P = a_O + α × r_OP + ω × (ω × r_OP),  (a_O, α) = P_o f + p_o,
  // so the box's swing is left to its dynamics instead of asked to level (holding its origin
  // asked the hands to force a swinging box's centre back, and a robot foot left the
  // ground). The box's desired position is then where it hangs with the pivot held.
  const Eigen::Vector3d p_IP = robot_handles_midpoint();
  p_pivot_last_ = p_IP;
  if (grasps_released_) {
    const Eigen::Vector3d r_OP = p_IP - in.q_object.p_IB;
    const Eigen::Vector3d w = in.nu_object.template tail<3>();
    const Eigen::Vector3d v_IP = in.nu_object.template head<3>() + w.cross(r_OP);
    Eigen::Matrix<double, 3, 6> S_P;
    S_P << Eigen::Matrix3d::Identity(), -spatial::skew(r_OP);
    const Eigen::Vector3d a_P = -p_.object_kd.template head<3>().cwiseProduct(v_IP) -
                                p_.object_kp.template head<3>().cwiseProduct(p_IP - p_pivot_held_);
    A.template middleRows<3>(kObjectPoseRow).noalias() = S_P * obj_acc_.P;
    b.template segment<3>(kObjectPoseRow) = a_P - S_P * obj_acc_.p - w.cross(w.cross(r_OP));
    A.template middleRows<3>(kObjectPoseRow + 3).setZero();
    b.template segment<3>(kObjectPoseRow + 3).setZero();
    out.p_object_des = in.q_object.p_IB + (p_pivot_held_ - p_IP);
    out.object_position_error = p_IP - p_pivot_held_;  // p − p_des, as the pivot is held
  } else {
    out.p_object_des = p_IO_des;
    out.object_position_error = e.e_p;
  }
  out.object_orientation_error = e.e_R;
}

template <class S>
void CollaborativeController<S>::assemble_cones() noexcept {
  auto& A = problem_.A;  // block diagonal; the zeros and the open bounds are set in configure()
  for (int i = 0; i < nc; ++i) {
    Eigen::Matrix3d R_IC;
    if (is_grasp_[i]) {
      R_IC = obj_.X_IH[i].linear() * p_.R_handle_cone[i];
    } else {
      const auto& c = S::contacts[i];
      R_IC = (c.agent == Agent::robot ? robot_.X_IC[local_index(i)] : human_.X_IC[local_index(i)])
                 .linear();
    }
    auto rows = A.template block<kConeRows, 6>(kConeRows * i, 6 * i);
    rotate_cone(cone_C_[i], R_IC, rows);
    problem_.u.template segment<kConeRows>(kConeRows * i) = cone_d_[i];
    // A released grasp asks no compression (row 16: the minimum normal force); the cost
    // drives its wrench to zero. (Held at zero by row 16 from both sides, the friction rows
    // meet at the cone's apex, linearly dependent, and the active set reports infeasible.)
    const bool released = grasps_released_ && is_grasp_[i] && S::contacts[i].agent == Agent::human;
    if (released) problem_.u(kConeRows * i + 16) = 0.0;
  }
}

}  // namespace ergolift::control
