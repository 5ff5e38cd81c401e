#pragma once
// The robot's reference postures along the person's motion, for trajectory advancement.
//
// The person's built-in motions travel a path of postures (human_motion.hpp), and the box,
// welded to their hands, moves with them. Two standing scenes of the robot at a low and a
// high box give references whose hands follow a path of their own: where it leaves the
// box's path, the point-held hands pull the arms away from the reference, and the postural
// task turns that error into swivel about the grasps. So the robot's references are made on
// the box's path: at n evenly spaced blends of the person's path, the box's displacement is
// the mean displacement of the person's hands, and the robot's hands go to their initial
// grasp points moved by it, each posture continued from the one before (the arms' swivel
// stays continuous). Either the arms alone reach (damped least squares on the arm joints;
// base, legs and torso keep the start's), or the whole body does (posture_at_handles.hpp:
// the soles where they are, the centre of mass above them, the legs bending for a low box).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "ergolift/contract/contacts.hpp"
#include "ergolift/rbd/algorithms.hpp"
#include "ergolift/sim/posture_at_handles.hpp"

namespace ergolift::sim {

struct RobotReferenceOptions {
  int postures = 5;              // n_ref + 1, at blends 0, 1/(n−1), …, 1
  bool whole_body = false;       // the whole body reaches (true) or the arms alone
  double damping = 1e-3;         // rad-scale damping of the arms' least-squares steps
  int iterations = 100;          // per posture, arms alone
  double tolerance = 1e-4;       // m, largest hand residual accepted
  PostureOptions body;           // the whole body's solve
};

// The robot's grasp contacts' frames, in S's order.
template <class S>
std::vector<int> robot_hand_frames() {
  std::vector<int> hands;
  for (const auto& c : S::contacts)
    if (c.agent == control::Agent::robot && c.kind == control::ContactKind::grasp) hands.push_back(c.frame);
  return hands;
}

// Each hand's arm: the joints that move it and neither a foot nor another hand.
template <class S>
std::vector<std::vector<int>> robot_arm_joints(const rbd::Configuration<typename S::Robot>& q) {
  using Robot = typename S::Robot;
  constexpr int nj = Robot::n_joints;
  std::vector<int> hands, feet;
  for (const auto& c : S::contacts)
    if (c.agent == control::Agent::robot) (c.kind == control::ContactKind::grasp ? hands : feet).push_back(c.frame);
  rbd::Workspace<Robot> ws;
  rbd::FrameJacobian<Robot> J;
  rbd::forward_kinematics<Robot>(q, ws);
  auto moves = [&](int frame, int j) {
    rbd::frame_jacobian<Robot>(ws, frame, J);
    return J.col(Robot::nv - nj + j).norm() > 1e-12;
  };
  std::vector<std::vector<int>> arm(hands.size());
  for (int j = 0; j < nj; ++j) {
    bool foot = false;
    for (int f : feet) foot = foot || moves(f, j);
    int owner = -1, count = 0;
    for (std::size_t h = 0; h < hands.size(); ++h)
      if (moves(hands[h], j)) {
        owner = static_cast<int>(h);
        ++count;
      }
    if (!foot && count == 1) arm[owner].push_back(j);
  }
  return arm;
}

// Moves the arm joints of q so that each robot hand reaches its target (damped least
// squares, within the joint limits); returns the largest hand residual (m).
template <class S>
double reach_with_the_arms(rbd::Configuration<typename S::Robot>& q, const std::vector<Eigen::Vector3d>& targets,
                           const RobotReferenceOptions& opt) {
  using Robot = typename S::Robot;
  constexpr int nj = Robot::n_joints;
  const std::vector<int> hands = robot_hand_frames<S>();
  const std::vector<std::vector<int>> arm = robot_arm_joints<S>(q);
  rbd::Workspace<Robot> ws;
  rbd::FrameJacobian<Robot> J;
  double worst = 0.0;
  for (std::size_t h = 0; h < hands.size(); ++h) {
    const std::vector<int>& joints = arm[h];
    Eigen::MatrixXd Ja(3, joints.size());
    for (int it = 0; it < opt.iterations; ++it) {
      rbd::forward_kinematics<Robot>(q, ws);
      const Eigen::Vector3d r = targets[h] - rbd::frame_position<Robot>(ws, hands[h]);
      if (r.norm() < 1e-10) break;
      rbd::frame_jacobian<Robot>(ws, hands[h], J);
      for (std::size_t c = 0; c < joints.size(); ++c) Ja.col(c) = J.col(Robot::nv - nj + joints[c]).template head<3>();
      const Eigen::Matrix3d G = Ja * Ja.transpose() + opt.damping * opt.damping * Eigen::Matrix3d::Identity();
      const Eigen::VectorXd step = Ja.transpose() * G.ldlt().solve(r);
      for (std::size_t c = 0; c < joints.size(); ++c) {
        const int j = joints[c];
        q.s(j) = std::clamp(q.s(j) + step(c), Robot::joint_limits[j].lower, Robot::joint_limits[j].upper);
      }
    }
    rbd::forward_kinematics<Robot>(q, ws);
    worst = std::max(worst, (targets[h] - rbd::frame_position<Robot>(ws, hands[h])).norm());
  }
  return worst;
}

// q_robot: the robot's start (its hands on the box at the person's first posture);
// human(λ): the person's configuration at blend λ ∈ [0, 1]. Throws std::runtime_error when
// the robot cannot reach the box somewhere on the path (naming the blend and the residual).
template <class S, class HumanAt>
std::vector<Eigen::VectorXd> robot_references_along_the_box(const rbd::Configuration<typename S::Robot>& q_robot,
                                                            const HumanAt& human,
                                                            const RobotReferenceOptions& opt = {}) {
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  std::vector<int> human_hands;
  for (const auto& c : S::contacts)
    if (c.agent == control::Agent::human && c.kind == control::ContactKind::grasp) human_hands.push_back(c.frame);
  const std::vector<int> robot_hands = robot_hand_frames<S>();
  if (robot_hands.empty() || human_hands.empty() || opt.postures < 2)
    throw std::invalid_argument("robot references: need robot and human grasps and two postures");

  auto human_hands_mean = [&](double lambda) {
    rbd::Workspace<Human> ws;
    rbd::forward_kinematics<Human>(human(lambda), ws);
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int f : human_hands) p += rbd::frame_position<Human>(ws, f);
    return Eigen::Vector3d(p / static_cast<double>(human_hands.size()));
  };
  const Eigen::Vector3d p_human0 = human_hands_mean(0.0);
  rbd::Workspace<Robot> ws;
  rbd::forward_kinematics<Robot>(q_robot, ws);
  std::vector<Eigen::Vector3d> p_hand0;
  for (int f : robot_hands) p_hand0.push_back(rbd::frame_position<Robot>(ws, f));

  std::vector<Eigen::VectorXd> postures{q_robot.s};
  rbd::Configuration<Robot> q = q_robot;
  for (int k = 1; k < opt.postures; ++k) {
    const double lambda = static_cast<double>(k) / (opt.postures - 1);
    const Eigen::Vector3d d = human_hands_mean(lambda) - p_human0;
    std::vector<Eigen::Vector3d> targets;
    for (const auto& p : p_hand0) targets.push_back(p + d);
    if (opt.whole_body) {
      try {
        q = robot_posture_at<S>(q, targets, opt.body);
      } catch (const std::runtime_error& e) {
        throw std::runtime_error("robot references: at blend " + std::to_string(lambda) + " of the person's motion " +
                                 e.what());
      }
    } else {
      const double residual = reach_with_the_arms<S>(q, targets, opt);
      if (!(residual <= opt.tolerance))
        throw std::runtime_error("robot references: at blend " + std::to_string(lambda) +
                                 " of the person's motion a robot hand stays " + std::to_string(residual) +
                                 " m from the box");
    }
    postures.push_back(q.s);
  }
  return postures;
}

}  // namespace ergolift::sim
