#pragma once
// The controller's parameters from a scenario file (and reference postures), checked
// against the scenario the kernels were generated from.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ergolift/codegen/scenario.hpp"
#include "ergolift/control/parameters.hpp"

namespace ergolift::config {

template <int N>
Eigen::Matrix<double, N, 1> fixed_vector(const codegen::Scenario& s, const std::string& key) {
  const std::vector<double>& v = s.parameters.at(key);
  if (static_cast<int>(v.size()) != N)
    throw codegen::InputError(s.path + ": parameters." + key + ": expected " +
                              std::to_string(N) + " values");
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
}

// Parameters for the generated scenario S from the scenario file `s` (the same file or one
// with the same agents and contacts) and the robot's reference postures (at least one).
template <class S>
control::ControllerParameters<S> controller_parameters(
    const codegen::Scenario& s, const std::vector<Eigen::VectorXd>& robot_postures) {
  using Params = control::ControllerParameters<S>;
  using Sizes = control::CoupledSizes<S>;
  Params p;
  if (static_cast<int>(s.contacts.size()) != Sizes::n_contacts)
    throw codegen::InputError(s.path + ": contacts: " + std::to_string(s.contacts.size()) +
                              " contacts, the kernels were generated for " +
                              std::to_string(Sizes::n_contacts));
  for (int i = 0; i < Sizes::n_contacts; ++i) {
    const codegen::Contact& c = s.contacts[i];
    if (c.name != S::contact_names[i])
      throw codegen::InputError(s.path + ": contacts[" + std::to_string(i) + "]: '" + c.name +
                                "' where the kernels have '" + std::string(S::contact_names[i]) +
                                "'");
    p.cones[i] = control::ConeParameters{c.friction, c.torsional_friction, c.min_normal_force,
                                         c.sole_x[0], c.sole_x[1], c.sole_y[0], c.sole_y[1]};
    p.point_grasp[i] = c.kind == codegen::ContactKind::grasp && c.point_hold;
    if (c.kind == codegen::ContactKind::grasp)
      p.R_handle_cone[i] =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), -c.normal).toRotationMatrix();
  }
  p.period = s.parameter("control_period");
  p.robot_momentum_gain = fixed_vector<6>(s, "robot_momentum_gain");
  p.object_kp = fixed_vector<6>(s, "object_pose_kp");
  p.object_kd = fixed_vector<6>(s, "object_pose_kd");
  p.postural_kp = s.parameter("robot_postural_kp");
  p.postural_kd = s.parameter("robot_postural_kd");
  p.torque_weight_robot = s.parameter("torque_weight_robot");
  p.torque_weight_human = s.parameter("torque_weight_human");
  p.human_foot_wrench_weight = s.parameter("human_foot_wrench_weight");
  p.wrench_regularization = s.parameter("wrench_regularization");
  if (!(p.wrench_regularization > 0.0) || !std::isfinite(p.wrench_regularization))
    throw codegen::InputError(s.path + ": parameters.wrench_regularization: must be positive (" +
                              std::to_string(p.wrench_regularization) + ")");
  p.advancement_gain = s.parameter("advancement_gain");
  p.advancement_max_step = s.parameter("advancement_max_step");
  if (s.parameters.count("robot_com_gain")) p.robot_com_gain = fixed_vector<3>(s, "robot_com_gain");
  p.robot_posture_momentum_gain = s.parameter("robot_posture_momentum_gain");
  if (!(p.robot_posture_momentum_gain >= 0.0) || !std::isfinite(p.robot_posture_momentum_gain))
    throw codegen::InputError(s.path + ": parameters.robot_posture_momentum_gain: must be "
                              "non-negative (" + std::to_string(p.robot_posture_momentum_gain) + ")");

  if (robot_postures.empty() || static_cast<int>(robot_postures.size()) > control::kMaxPostures)
    throw codegen::InputError(s.path + ": references: " + std::to_string(robot_postures.size()) +
                              " postures (1 to " + std::to_string(control::kMaxPostures) +
                              " allowed)");
  p.n_postures = static_cast<int>(robot_postures.size());
  for (int i = 0; i < p.n_postures; ++i) {
    if (robot_postures[i].size() != Sizes::nj_robot || !robot_postures[i].allFinite())
      throw codegen::InputError(s.path + ": references: posture " + std::to_string(i) +
                                " has " + std::to_string(robot_postures[i].size()) +
                                " finite robot joints, expected " +
                                std::to_string(Sizes::nj_robot));
    p.postures[i] = robot_postures[i];
  }

  // Each robot hand follows the person's hand whose handle lies on the same side of the
  // object (the nearest handle in the object's frame).
  int pair = 0;
  for (int r = 0; r < Sizes::n_contacts && pair < 2; ++r) {
    const auto& cr = S::contacts[r];
    if (cr.kind != control::ContactKind::grasp || cr.agent != control::Agent::robot) continue;
    const auto& p_r = S::Object::p_BF[cr.object_frame];
    int best = -1;
    double best_d = 0.0;
    for (int h = 0; h < Sizes::n_contacts; ++h) {
      const auto& ch = S::contacts[h];
      if (ch.kind != control::ContactKind::grasp || ch.agent != control::Agent::human) continue;
      const auto& p_h = S::Object::p_BF[ch.object_frame];
      const double d = std::hypot(p_r[1] - p_h[1], p_r[2] - p_h[2]);
      if (best < 0 || d < best_d) {
        best = h;
        best_d = d;
      }
    }
    if (best >= 0) p.hand_pairs[pair++] = {r, best};
  }
  if (pair == 0)
    throw codegen::InputError(s.path + ": contacts: trajectory advancement needs a robot grasp "
                              "and a human grasp");
  return p;
}

}  // namespace ergolift::config
