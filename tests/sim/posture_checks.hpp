#pragma once
// Both agents' postures at the box's handles (host/sim/loop posture_at_handles.hpp), checked
// on a generated scenario S independently of the solver: every sole where it was, each hand
// at its handle, the centre of mass above the soles' centre, joints within their bounds;
// the person squats (knees bent, the pelvis near upright), the robot bends its knees for a
// low box; handles out of reach fail clearly.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ergolift/config/standing_scene.hpp"
#include "ergolift/sim/posture_at_handles.hpp"

namespace ergolift::test {

// The soles of `feet` where they were in ws0, the hands (frames `grips`) at `handles`, the
// centre of mass above the soles' centre, the joints within [lower, upper].
template <class Model>
void expect_at_handles(const rbd::Configuration<Model>& q0, const rbd::Configuration<Model>& q,
                       const std::vector<int>& feet, const std::vector<int>& grips,
                       const std::vector<Eigen::Vector3d>& handles, const std::vector<double>& lower,
                       const std::vector<double>& upper) {
  rbd::Workspace<Model> ws0, ws;
  rbd::forward_kinematics<Model>(q0, ws0);
  rbd::forward_kinematics<Model>(q, ws);
  Eigen::Vector2d support = Eigen::Vector2d::Zero();
  for (int f : feet) {
    const Eigen::Isometry3d X0 = rbd::frame_pose<Model>(ws0, f), X = rbd::frame_pose<Model>(ws, f);
    EXPECT_LT((X.translation() - X0.translation()).norm(), 1e-7) << "sole " << f;
    EXPECT_LT(Eigen::AngleAxisd(X.linear() * X0.linear().transpose()).angle(), 1e-7) << "sole " << f;
    support += X.translation().head<2>() / static_cast<double>(feet.size());
  }
  for (std::size_t k = 0; k < grips.size(); ++k)
    EXPECT_LT((rbd::frame_position<Model>(ws, grips[k]) - handles[k]).norm(), 1e-7) << "hand " << k;
  EXPECT_LT((rbd::center_of_mass<Model>(ws).template head<2>() - support).norm(), 1e-7);
  for (int j = 0; j < Model::n_joints; ++j) {
    EXPECT_GE(q.s(j), lower[j] - 1e-12) << Model::joint_names[j];
    EXPECT_LE(q.s(j), upper[j] + 1e-12) << Model::joint_names[j];
  }
}

// The robot reaches a box at `height` from its standing scene at `stand_height` with its
// whole body, the elbows `elbow_margin` inside their limits: returns the sum of its knees'
// bend (rad).
template <class S>
double expect_robot_posture_at_handles(const scenario::Scenario& scenario, const config::ArmJoints& robot_arms,
                                       const config::ArmJoints& human_arms, double stand_height, double height,
                                       double elbow_margin) {
  using Robot = typename S::Robot;
  using Object = typename S::Object;
  const auto scene = config::StandingScene<S>::make(scenario, robot_arms, human_arms, stand_height, elbow_margin);
  sim::PostureOptions body;
  for (int j = 0; j < Robot::n_joints; ++j) {
    body.lower.push_back(Robot::joint_limits[j].lower);
    body.upper.push_back(Robot::joint_limits[j].upper);
  }
  for (const auto& name : robot_arms.elbow) {
    const int j = rbd::joint_index<Robot>(name);
    body.lower[j] += elbow_margin;
    body.upper[j] -= elbow_margin;
  }
  body.trunk_weight = 100.0;  // the squat's (SimOptions::robot_squat_trunk_weight)
  std::vector<int> grips, feet;
  auto handles_at = [&](double z) {
    std::vector<Eigen::Vector3d> handles;
    Eigen::Vector3d p_box = scene.inputs.q_object.p_IB;
    p_box.z() = z;
    for (const auto& c : S::contacts)
      if (c.agent == control::Agent::robot && c.kind == control::ContactKind::grasp)
        handles.push_back(p_box + Eigen::Map<const Eigen::Vector3d>(Object::p_BF[c.object_frame].data()));
    return handles;
  };
  for (const auto& c : S::contacts)
    if (c.agent == control::Agent::robot) (c.kind == control::ContactKind::grasp ? grips : feet).push_back(c.frame);
  // Down in 5 cm steps of the box, each solve continued from the one before.
  rbd::Configuration<Robot> q = scene.inputs.q_robot;
  const int steps = static_cast<int>(std::ceil(std::abs(stand_height - height) / 0.05));
  for (int k = 1; k <= steps; ++k)
    q = sim::robot_posture_at<S>(q, handles_at(stand_height + (height - stand_height) * k / steps), body);
  expect_at_handles<Robot>(scene.inputs.q_robot, q, feet, grips, handles_at(height), body.lower, body.upper);
  double bend = 0.0;
  for (int j = 0; j < Robot::n_joints; ++j)
    if (std::string_view(Robot::joint_names[j]).find("nee") != std::string_view::npos) bend += std::abs(q.s(j));
  // Handles 3 m up are out of reach: a clear error naming the residual.
  try {
    (void)sim::robot_posture_at<S>(q, handles_at(3.0), body);
    ADD_FAILURE() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the robot's posture"), std::string::npos) << e.what();
  }
  return bend;
}

template <class S>
void expect_human_posture_at_handles(const scenario::Scenario& scenario, const config::ArmJoints& robot_arms,
                                     const config::ArmJoints& human_arms) {
  using Human = typename S::Human;
  using Object = typename S::Object;
  const auto scene = config::StandingScene<S>::make(scenario, robot_arms, human_arms, 0.60, 0.6);
  std::vector<Eigen::Vector3d> handles;
  std::vector<int> grips, feet;
  for (const auto& c : S::contacts) {
    if (c.agent != control::Agent::human) continue;
    if (c.kind == control::ContactKind::grasp) {
      grips.push_back(c.frame);
      handles.push_back(scene.inputs.q_object.p_IB +
                        Eigen::Map<const Eigen::Vector3d>(Object::p_BF[c.object_frame].data()));
    } else {
      feet.push_back(c.frame);
    }
  }
  const rbd::Configuration<Human> q0 = scene.inputs.q_human;
  const rbd::Configuration<Human> q = sim::human_posture_at<S>(q0, handles);
  std::vector<double> lower, upper;
  for (const auto& l : Human::joint_limits) {
    lower.push_back(l.lower);
    upper.push_back(l.upper);
  }
  expect_at_handles<Human>(q0, q, feet, grips, handles, lower, upper);
  int bent_knees = 0;
  for (int j = 0; j < Human::n_joints; ++j) {
    if (std::string_view(Human::joint_names[j]).find("nee") != std::string_view::npos)
      bent_knees += std::abs(q.s(j)) > 0.5;
  }
  EXPECT_EQ(bent_knees, 2);  // a squat: both knees past 0.5 rad
  // The pelvis turns less than 0.5 rad from the standing scene's (no stoop).
  EXPECT_LT(Eigen::AngleAxisd(q.R_IB * q0.R_IB.transpose()).angle(), 0.5);

  // Handles 3 m up are out of reach: a clear error naming the residual.
  std::vector<Eigen::Vector3d> high = handles;
  for (auto& p : high) p.z() = 3.0;
  try {
    (void)sim::human_posture_at<S>(q0, high);
    ADD_FAILURE() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("stay"), std::string::npos) << e.what();
  }
}

}  // namespace ergolift::test
