#pragma once
// The measures of the closed loop (closed_loop.hpp), gathered into its report
// (simulation.hpp: SimReport): at every tick, one log sample of the state the world's step
// started from and the running extremes and sums; the failures that end a run (the robot
// fell, the box dropped, the QP failed, the controller stopped); at the end, the RMS values,
// the following of the person's hands and the controller's compute times.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/sim/human_motion.hpp"
#include "ergolift/sim/measures.hpp"
#include "ergolift/sim/person_driver.hpp"
#include "ergolift/sim/simulation.hpp"
#include "ergolift/sim/world.hpp"

namespace ergolift::sim {

// The robot's joints s with its base placed as the controller places its references: the
// first robot foot where it is in q_start.
template <class S>
rbd::Configuration<typename S::Robot> on_the_start_feet(const rbd::Configuration<typename S::Robot>& q_start,
                                                        const Eigen::VectorXd& s) {
  using Robot = typename S::Robot;
  int anchor = -1;
  for (const auto& c : S::contacts)
    if (anchor < 0 && c.agent == control::Agent::robot && c.kind == control::ContactKind::foot) anchor = c.frame;
  rbd::Workspace<Robot> ws;
  rbd::forward_kinematics<Robot>(q_start, ws);
  const Eigen::Isometry3d X_I_anchor = rbd::frame_pose<Robot>(ws, anchor);
  rbd::Configuration<Robot> q;
  q.s = s;
  rbd::forward_kinematics<Robot>(q, ws);
  const Eigen::Isometry3d X_IB = X_I_anchor * rbd::frame_pose<Robot>(ws, anchor).inverse();
  q.p_IB = X_IB.translation();
  q.R_IB = X_IB.linear();
  return q;
}

template <class S>
class ClosedLoopMeasures {
 public:
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  using Inputs = control::ControllerInputs<S>;
  using Outputs = control::ControllerOutputs<S>;
  using PersonTick = typename PersonDriver<S>::Tick;

  // The scene the run starts from: the robot at q_robot_start and its last reference
  // posture s_robot_last, the person's low and high poses; root0 the robot's root height.
  ClosedLoopMeasures(const SimOptions& opt, double dt, int n_ticks, double advancement_gain,
                     const rbd::Configuration<Robot>& q_robot_start, const Eigen::VectorXd& s_robot_last,
                     const HumanPose& pose_low, const HumanPose& pose_high, double root0)
      : opt_(opt), dt_(dt), root0_(root0), q_robot_start_(q_robot_start) {
    rep_.motion = opt.motion;
    rep_.drives = opt.drives;
    rep_.advancement_gain = advancement_gain;
    rep_.robot_hand_height[0] = hands_z<Robot>(q_robot_start, control::Agent::robot);
    rep_.robot_hand_height[1] = hands_z<Robot>(on_the_start_feet<S>(q_robot_start, s_robot_last), control::Agent::robot);
    rep_.human_hand_height[0] = hands_z<Human>(human_configuration<S>(pose_low), control::Agent::human);
    rep_.human_hand_height[1] = hands_z<Human>(human_configuration<S>(pose_high), control::Agent::human);
    for (const auto n : S::contact_names) rep_.contact_names.emplace_back(n);
    tick_ms_.reserve(n_ticks);
    rep_.compression_min = rep_.compression_min_robot = rep_.planned_compression_min = rep_.cop_margin_min =
        std::numeric_limits<double>::infinity();
    rep_.psi_min = std::numeric_limits<double>::infinity();
    rep_.box_height[0] = std::numeric_limits<double>::infinity();
    rep_.box_height[1] = -rep_.box_height[0];
    rep_.psi_max = -rep_.psi_min;
    z_reference_.reserve(n_ticks);
    z_person_.reserve(n_ticks);
  }

  const SimReport& report() const { return rep_; }

  // How far the robot's joints went beyond their limits, in the inputs of the tick at t.
  void joint_limits(const Inputs& in, double t) {
    for (int j = 0; j < Robot::n_joints; ++j) {
      const auto& limit = Robot::joint_limits[j];
      const double excess = std::max({0.0, limit.lower - in.q_robot.s(j), in.q_robot.s(j) - limit.upper});
      if (excess > rep_.joint_limit_excess_max) {
        rep_.joint_limit_excess_max = excess;
        rep_.joint_limit_excess_joint = std::string(Robot::joint_names[j]);
        rep_.joint_limit_excess_time = t;
      }
    }
  }

  // The controller's status at t; false (the run failed) when it stopped.
  bool controller_status(control::TickStatus status, double tick_ms, double t) {
    tick_ms_.push_back(tick_ms);
    if (status == control::TickStatus::invalid_input || status == control::TickStatus::not_active) {
      rep_.failed = true;
      rep_.failure = "controller tick status " + std::to_string(static_cast<int>(status)) + " at t = " +
                     std::to_string(t) + " s";
      return false;
    }
    // A relaxed tick (the simpler problem's torques) is counted, not a failure of the run.
    const bool relaxed = status == control::TickStatus::qp_relaxed;
    if (relaxed) ++rep_.qp_relaxed_ticks;
    else if (status != control::TickStatus::ok) ++rep_.qp_failed_ticks;
    failed_run_ = status == control::TickStatus::ok || relaxed ? 0 : failed_run_ + 1;
    return true;
  }

  // Tick k (at t) after the world's step: its sample, and the report's extremes and sums.
  SimSample sample(int k, double t, control::TickStatus status, const Inputs& in, const Outputs& out,
                   const World& world, const PersonTick& person) {
    for (int j = 0; j < out.tau_robot.size(); ++j)
      rep_.torque_ratio_max = std::max(rep_.torque_ratio_max, std::abs(out.tau_robot(j)) / world.effort_limits()(j));
    // The references' joint speeds against the joints' limits (between consecutive ticks).
    if (have_s_des_ && t > t_s_des_)
      for (int j = 0; j < out.s_des.size(); ++j) {
        const double v = S::Robot::joint_limits[j].velocity;
        if (v > 0.0)
          rep_.reference_speed_ratio_max = std::max(
              rep_.reference_speed_ratio_max, std::abs(out.s_des(j) - s_des_prev_(j)) / (t - t_s_des_) / v);
      }
    s_des_prev_ = out.s_des;
    t_s_des_ = t;
    have_s_des_ = true;
    SimSample smp;
    smp.time = t;
    box_errors(in, out, smp);
    following(out, person);
    smp.psi = out.psi;
    rep_.psi_min = std::min(rep_.psi_min, smp.psi);
    rep_.psi_max = std::max(rep_.psi_max, smp.psi);
    // The simulated forces count once the welds have settled (SimOptions::force_settle_time).
    const bool settled = t >= opt_.force_settle_time;
    grasp_compression(out, world, settled, smp);
    const Eigen::Vector3d com = world.robot_com();
    for (int a = 0; a < 3; ++a) {
      smp.robot_com[a] = com(a);
      smp.robot_com_des[a] = out.p_com_des(a);
    }
    smp.human_torque_norm = person.tau.norm();
    smp.human_torque_norm_alone = person.tau_alone.norm();
    sum_tau2_ += person.tau.squaredNorm();
    sum_tau2_alone_ += person.tau_alone.squaredNorm();
    centre_of_pressure(world, settled, smp);
    smp.tick_status = static_cast<int>(status);
    smp.tick_ms = tick_ms_.back();
    smp.wrenches.assign(out.wrenches.data(), out.wrenches.data() + out.wrenches.size());
    rep_.ticks = k + 1;
    return smp;
  }

  // Whether the run failed at the sample's tick: the robot fell, the box dropped or the QP
  // kept failing.
  bool failed(const World& world, const Outputs& out, const SimSample& smp) {
    const double t = smp.time;
    const double root = world.robot_root_height();
    const Eigen::Vector3d p_obj(smp.p_object[0], smp.p_object[1], smp.p_object[2]);
    if (root < opt_.fall_height_ratio * root0_) {
      rep_.failed = true;
      rep_.failure = "the robot fell: root height " + std::to_string(root) + " m at t = " + std::to_string(t) + " s";
    } else if (p_obj.z() < out.p_object_des.z() - opt_.box_drop) {
      rep_.failed = true;
      rep_.failure = "the box dropped: " + std::to_string(out.p_object_des.z() - p_obj.z()) +
                     " m below its desired height at t = " + std::to_string(t) + " s";
    } else if (failed_run_ > opt_.qp_failure_ticks) {
      rep_.failed = true;
      rep_.failure = "the QP failed for " + std::to_string(failed_run_) + " consecutive ticks at t = " +
                     std::to_string(t) + " s";
    }
    return rep_.failed;
  }

  // The report once the run ended; wall0 is when the run started.
  SimReport finish(std::chrono::steady_clock::time_point wall0) {
    const double n = std::max(1, rep_.ticks);
    for (int a = 0; a < 3; ++a) rep_.position_error[a].rms = std::sqrt(sum_e2_[a] / n);
    rep_.orientation_error.rms = std::sqrt(sum_o2_ / n);
    for (int a = 0; a < 3; ++a) rep_.orientation_axis[a].rms = std::sqrt(sum_axis2_[a] / n);
    measure_following(z_reference_, z_person_, dt_, rep_);
    rep_.human_torque_rms = std::sqrt(sum_tau2_ / n);
    rep_.human_torque_rms_alone = std::sqrt(sum_tau2_alone_ / n);
    rep_.human_torque_reduction =
        rep_.human_torque_rms_alone > 0.0 ? 100.0 * (1.0 - rep_.human_torque_rms / rep_.human_torque_rms_alone) : 0.0;
    rep_.torque_limit_exceeded = rep_.torque_ratio_max > 1.0;
    rep_.duration = rep_.ticks * dt_;
    rep_.tick_ms_p50 = measures::percentile(tick_ms_, 0.5);
    rep_.tick_ms_p99 = measures::percentile(tick_ms_, 0.99);
    rep_.tick_ms_max = tick_ms_.empty() ? 0.0 : *std::max_element(tick_ms_.begin(), tick_ms_.end());
    rep_.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return rep_;
  }

 private:
  // The mean height of the agent's grasp frames in configuration q.
  template <class Model>
  static double hands_z(const rbd::Configuration<Model>& q, control::Agent agent) {
    rbd::Workspace<Model> ws;
    rbd::forward_kinematics<Model>(q, ws);
    double z = 0.0;
    int n = 0;
    for (const auto& c : S::contacts)
      if (c.agent == agent && c.kind == control::ContactKind::grasp) {
        z += rbd::frame_pose<Model>(ws, c.frame).translation().z();
        ++n;
      }
    return z / n;
  }

  static double mean_height(const std::vector<Eigen::Vector3d>& positions) {
    double z = 0.0;
    for (const auto& p : positions) z += p.z();
    return z / static_cast<double>(positions.size());
  }

  void box_errors(const Inputs& in, const Outputs& out, SimSample& smp) {
    for (int a = 0; a < 3; ++a) {
      smp.p_object[a] = in.q_object.p_IB(a);
      smp.p_object_des[a] = out.p_object_des(a);
      // On its own clock the robot computer's error is against its own estimate of the box,
      // which the simulator does not see: the world's box against its desired position.
      smp.error[a] = opt_.realtime ? in.q_object.p_IB(a) - out.p_object_des(a) : out.object_position_error(a);
      rep_.position_error[a].max = std::max(rep_.position_error[a].max, std::abs(smp.error[a]));
      sum_e2_[a] += smp.error[a] * smp.error[a];
    }
    rep_.box_height[0] = std::min(rep_.box_height[0], smp.p_object[2]);
    rep_.box_height[1] = std::max(rep_.box_height[1], smp.p_object[2]);
    smp.orientation_error = std::asin(std::min(1.0, out.object_orientation_error.norm()));
    rep_.orientation_error.max = std::max(rep_.orientation_error.max, smp.orientation_error);
    sum_o2_ += smp.orientation_error * smp.orientation_error;
    for (int a = 0; a < 3; ++a) {
      const double e = out.object_orientation_error(a);
      rep_.orientation_axis[a].max = std::max(rep_.orientation_axis[a].max, std::abs(e));
      sum_axis2_[a] += e * e;
    }
  }

  // Following: the robot's reference hand heights at ψ, and the person's hand heights.
  void following(const Outputs& out, const PersonTick& person) {
    rbd::forward_kinematics<Robot>(on_the_start_feet<S>(q_robot_start_, out.s_des), ws_reference_);
    std::vector<Eigen::Vector3d> p_hands;
    for (const auto& c : S::contacts)
      if (c.agent == control::Agent::robot && c.kind == control::ContactKind::grasp)
        p_hands.push_back(rbd::frame_position<Robot>(ws_reference_, c.frame));
    z_reference_.push_back(mean_height(p_hands));
    std::vector<Eigen::Vector3d> p_person;
    for (const auto& X : person.X_I_hands) p_person.push_back(X.translation());
    z_person_.push_back(mean_height(p_person));
  }

  void grasp_compression(const Outputs& out, const World& world, bool settled, SimSample& smp) {
    smp.compression_min = std::numeric_limits<double>::infinity();
    for (int g = 0; g < static_cast<int>(world.grasps().size()); ++g) {
      const GraspWeld& gw = world.grasps()[g];
      const Eigen::Vector3d n_I = world.handle_rotation(g) * gw.normal_O;
      const double c = world.grasp_wrench_on_object(g).head<3>().dot(n_I);
      // Only the robot squeezes in simulation (the person's welds are kinematic).
      if (gw.robot) smp.compression_min = std::min(smp.compression_min, c);
      // f* is what the box applies to the hand: compression along −n.
      const double planned = -out.wrenches.template segment<3>(6 * gw.contact_index).dot(n_I);
      rep_.planned_compression_min = std::min(rep_.planned_compression_min, planned);
    }
    if (settled) rep_.compression_min = std::min(rep_.compression_min, smp.compression_min);
    rep_.compression_min_robot = rep_.compression_min;
  }

  void centre_of_pressure(const World& world, bool settled, SimSample& smp) {
    double n_total = 0.0;
    Eigen::Vector2d cop = Eigen::Vector2d::Zero();
    std::vector<Eigen::Vector2d> corners;
    for (const auto& f : world.robot_feet())
      if (f.normal_force > 1.0) {
        n_total += f.normal_force;
        cop += f.normal_force * f.cop.head<2>();
        corners.insert(corners.end(), f.corners.begin(), f.corners.end());
      }
    if (n_total > 0.0) {
      smp.robot_cop[0] = cop.x() / n_total;
      smp.robot_cop[1] = cop.y() / n_total;
    }
    smp.cop_margin =
        n_total > 0.0 ? measures::hull_margin(corners, cop / n_total) : -std::numeric_limits<double>::infinity();
    if (settled) rep_.cop_margin_min = std::min(rep_.cop_margin_min, smp.cop_margin);
  }

  const SimOptions& opt_;
  double dt_, root0_;
  rbd::Configuration<Robot> q_robot_start_;
  SimReport rep_;
  std::vector<double> tick_ms_;
  double sum_e2_[3]{}, sum_o2_ = 0.0, sum_axis2_[3]{}, sum_tau2_ = 0.0, sum_tau2_alone_ = 0.0;
  int failed_run_ = 0;
  Eigen::Matrix<double, S::Robot::n_joints, 1> s_des_prev_;
  double t_s_des_ = 0.0;
  bool have_s_des_ = false;
  rbd::Workspace<Robot> ws_reference_;
  std::vector<double> z_reference_, z_person_;
};

}  // namespace ergolift::sim
