#pragma once
// The controller's parameters for the generated scenario S, at setup (may allocate, throws
// InputError with one line): the contacts' cones from S's generated contact descriptions,
// the gains and weights from a parameter set (S's generated one, a parameters file over it,
// or a scenario file's), and the reference postures.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ergolift/contract/contacts.hpp"
#include "ergolift/control/parameters.hpp"
#include "ergolift/input_error.hpp"
#include "ergolift/scenario/parameters.hpp"
#include "ergolift/scenario/scenario.hpp"

namespace ergolift::config {

// The parameters S was generated with (its scenario's `parameters:` over the defaults).
template <class S>
scenario::ParameterSet generated_parameters() {
  scenario::ParameterSet set;
  for (const auto& p : S::parameters)
    set.emplace(std::string(p.name), std::vector<double>(p.values, p.values + p.size));
  return set;
}

// `where` names the key in errors: "<file>: parameters." for a scenario, "<file>: " for a
// parameters file.
template <int N>
Eigen::Matrix<double, N, 1> fixed_vector(const scenario::ParameterSet& set, const std::string& where,
                                         const std::string& key) {
  const auto it = set.find(key);
  if (it == set.end() || static_cast<int>(it->second.size()) != N)
    throw InputError(where + key + ": expected " + std::to_string(N) + " values");
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(it->second.data());
}

inline double scalar(const scenario::ParameterSet& set, const std::string& where, const std::string& key) {
  return fixed_vector<1>(set, where, key)(0);
}

// Each robot hand follows the person's hand whose handle lies on the same side of the
// object (the nearest handle in the object's frame).
template <class S>
void pair_hands(control::ControllerParameters<S>& p, const std::string& source) {
  using Sizes = control::CoupledSizes<S>;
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
    throw InputError(source + ": contacts: trajectory advancement needs a robot grasp and a human grasp");
}

// The controller's parameters of S from the parameter set `set` of file `source`, whose
// keys errors name as `where` + key; no reference posture yet.
template <class S>
control::ControllerParameters<S> controller_parameters(const scenario::ParameterSet& set,
                                                       const std::string& source,
                                                       const std::string& where) {
  using Sizes = control::CoupledSizes<S>;
  control::ControllerParameters<S> p;
  for (int i = 0; i < Sizes::n_contacts; ++i) {
    const control::ContactDescription& c = S::contact_descriptions[i];
    p.cones[i] = control::cone_parameters(c);
    p.point_grasp[i] = c.kind == control::ContactKind::grasp && c.point_hold;
    if (c.kind == control::ContactKind::grasp) p.R_handle_cone[i] = control::R_handle_cone(c);
  }
  p.period = scalar(set, where, "control_period");
  p.robot_momentum_gain = fixed_vector<6>(set, where, "robot_momentum_gain");
  p.object_kp = fixed_vector<6>(set, where, "object_pose_kp");
  p.object_kd = fixed_vector<6>(set, where, "object_pose_kd");
  p.postural_kp = scalar(set, where, "robot_postural_kp");
  p.postural_kd = scalar(set, where, "robot_postural_kd");
  p.torque_weight_robot = scalar(set, where, "torque_weight_robot");
  p.torque_weight_human = scalar(set, where, "torque_weight_human");
  p.human_foot_wrench_weight = scalar(set, where, "human_foot_wrench_weight");
  p.wrench_regularization = scalar(set, where, "wrench_regularization");
  if (!(p.wrench_regularization > 0.0) || !std::isfinite(p.wrench_regularization))
    throw InputError(where + "wrench_regularization: must be positive (" +
                     std::to_string(p.wrench_regularization) + ")");
  p.advancement_gain = scalar(set, where, "advancement_gain");
  p.advancement_max_step = scalar(set, where, "advancement_max_step");
  p.robot_com_gain = fixed_vector<3>(set, where, "robot_com_gain");
  p.robot_posture_momentum_gain = scalar(set, where, "robot_posture_momentum_gain");
  if (!(p.robot_posture_momentum_gain >= 0.0) || !std::isfinite(p.robot_posture_momentum_gain))
    throw InputError(where + "robot_posture_momentum_gain: must be non-negative (" +
                     std::to_string(p.robot_posture_momentum_gain) + ")");
  p.lowering_time = scalar(set, where, "lowering_time");
  if (!(p.lowering_time > 0.0) || !std::isfinite(p.lowering_time))
    throw InputError(where + "lowering_time: must be positive (" + std::to_string(p.lowering_time) + ")");
  p.relaxed_task_weight = scalar(set, where, "relaxed_task_weight");
  if (!(p.relaxed_task_weight >= 0.0) || !std::isfinite(p.relaxed_task_weight))
    throw InputError(where + "relaxed_task_weight: must be non-negative (" +
                     std::to_string(p.relaxed_task_weight) + ")");
  p.reference_speed_fraction = scalar(set, where, "reference_speed_fraction");
  if (!(p.reference_speed_fraction > 0.0 && p.reference_speed_fraction <= 1.0))
    throw InputError(where + "reference_speed_fraction: must be above 0 and at most 1 (" +
                     std::to_string(p.reference_speed_fraction) + ")");
  const double hold = scalar(set, where, "qp_failure_hold_ticks");
  if (!(hold >= 0.0 && hold <= 1e6 && hold == std::floor(hold)))
    throw InputError(where + "qp_failure_hold_ticks: must be a whole number of ticks from 0 to 1000000 (" +
                     std::to_string(hold) + ")");
  p.qp_failure_hold_ticks = static_cast<int>(hold);
  pair_hands(p, source);
  return p;
}

// The same from a scenario file whose agents and contacts must be the ones S was generated
// from (the kernels and the cones would otherwise disagree with the file).
template <class S>
control::ControllerParameters<S> controller_parameters(const scenario::Scenario& s) {
  using Sizes = control::CoupledSizes<S>;
  if (static_cast<int>(s.contacts.size()) != Sizes::n_contacts)
    throw InputError(s.path + ": contacts: " + std::to_string(s.contacts.size()) +
                     " contacts, the kernels were generated for " + std::to_string(Sizes::n_contacts));
  for (int i = 0; i < Sizes::n_contacts; ++i) {
    const scenario::Contact& c = s.contacts[i];
    const std::string field = s.path + ": contacts[" + std::to_string(i) + "]";
    if (c.name != S::contact_names[i])
      throw InputError(field + ": '" + c.name + "' where the kernels have '" +
                       std::string(S::contact_names[i]) + "'");
    const control::ContactDescription& g = S::contact_descriptions[i];
    if (c.kind != g.kind || c.friction != g.friction || c.torsional_friction != g.torsional_friction ||
        c.min_normal_force != g.min_normal_force || c.sole_x != g.sole_x || c.sole_y != g.sole_y ||
        c.normal != g.normal || c.point_hold != g.point_hold)
      throw InputError(field + ": '" + c.name +
                       "' differs from the contact the kernels were generated with (regenerate them)");
  }
  return controller_parameters<S>(s.parameters, s.path, s.path + ": parameters.");
}

// Sets the robot's reference postures (1 to kMaxPostures, each of the robot's joints), read
// from `where`.
template <class S>
void set_postures(control::ControllerParameters<S>& p, const std::vector<Eigen::VectorXd>& robot_postures,
                  const std::string& where) {
  using Sizes = control::CoupledSizes<S>;
  if (robot_postures.empty() || static_cast<int>(robot_postures.size()) > control::kMaxPostures)
    throw InputError(where + ": references: " + std::to_string(robot_postures.size()) +
                     " postures (1 to " + std::to_string(control::kMaxPostures) + " allowed)");
  p.n_postures = static_cast<int>(robot_postures.size());
  for (int i = 0; i < p.n_postures; ++i) {
    if (robot_postures[i].size() != Sizes::nj_robot || !robot_postures[i].allFinite())
      throw InputError(where + ": references: posture " + std::to_string(i) + " has " +
                       std::to_string(robot_postures[i].size()) + " finite robot joints, expected " +
                       std::to_string(Sizes::nj_robot));
    p.postures[i] = robot_postures[i];
  }
}

template <class S>
control::ControllerParameters<S> controller_parameters(const scenario::Scenario& s,
                                                       const std::vector<Eigen::VectorXd>& robot_postures) {
  control::ControllerParameters<S> p = controller_parameters<S>(s);
  set_postures(p, robot_postures, s.path);
  return p;
}

}  // namespace ergolift::config
