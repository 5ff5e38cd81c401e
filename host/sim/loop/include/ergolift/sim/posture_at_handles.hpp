#pragma once
// An agent's posture with its hands at the box's handles, for the built-in motions: the
// person's path, and the robot's start and reference postures.
//
// A standing scene (config::StandingScene) places each agent at the box and reaches for it
// with the arms alone; a box lower than the arms reach needs the whole body. From a
// starting posture, weighted damped least squares on the base pose and every joint solves
//   every sole where it is (pose),   each hand at its handle (position),
//   the centre of mass above the soles' centre (horizontal: the agent balances),
// and, with the trunk and the pelvis's orientation weighted `trunk_weight` times the other
// coordinates, lowers the hands by bending the legs more than the back: a squat lift, the
// back kept near upright. Steps of at most `max_step`, within the joint limits: a joint at
// its limit that the step would push through is held and the step recomputed on the others
// (clamping alone stalls, the held joint taking its share of every step). The knees start
// bent, since a straight knee cannot lower the hips to first order.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "ergolift/contract/contacts.hpp"
#include "ergolift/rbd/algorithms.hpp"

namespace ergolift::sim {

struct PostureOptions {
  double trunk_weight = 100.0;  // the pelvis's orientation and the joints that move both hands
  double damping = 1e-6;
  int iterations = 3000;
  double tolerance = 1e-7;     // m, rad: the largest residual accepted
  double max_step = 0.05;      // rad (m for the base) per iteration
  double knee_start = 0.3;     // rad
  // The centre of mass above the soles' centre. Off, the posture is the one nearest the start
  // (in the weighted norm) with the soles and the hands where they must be: for postures
  // between two planned ones, whose balance comes with the box's load.
  bool balance = true;
  // Joint bounds narrower than the model's limits (for example elbows kept off straight);
  // empty: the model's limits.
  std::vector<double> lower, upper;
};

// Where an agent's hands hold the box at pose (p_box, R_box): its grasp contacts' handles,
// in S's order.
template <class S>
std::vector<Eigen::Vector3d> handle_positions(control::Agent agent, const Eigen::Vector3d& p_box,
                                              const Eigen::Matrix3d& R_box) {
  std::vector<Eigen::Vector3d> p;
  for (const auto& c : S::contacts)
    if (c.agent == agent && c.kind == control::ContactKind::grasp)
      p.push_back(p_box + R_box * Eigen::Map<const Eigen::Vector3d>(S::Object::p_BF[c.object_frame].data()));
  return p;
}

// Model: the agent's generated model (S::Robot or S::Human); q: its starting posture (feet
// on the floor); hands: the handles' positions, in the order of the agent's grasp contacts
// in S. Returns the posture; throws std::runtime_error naming the residual when the tasks
// cannot be met.
template <class S, class Model>
rbd::Configuration<Model> posture_at_handles(control::Agent agent, rbd::Configuration<Model> q,
                                             const std::vector<Eigen::Vector3d>& hands,
                                             const PostureOptions& opt = {}) {
  constexpr int nv = Model::nv, nj = Model::n_joints;
  std::vector<int> feet, grips;
  for (const auto& c : S::contacts)
    if (c.agent == agent)
      (c.kind == control::ContactKind::foot ? feet : grips).push_back(c.frame);
  if (grips.size() != hands.size()) throw std::invalid_argument("posture at the handles: one handle per hand");
  rbd::Workspace<Model> ws;
  rbd::FrameJacobian<Model> J;
  rbd::CentroidalMatrix<Model> A_G;
  rbd::forward_kinematics<Model>(q, ws);
  std::vector<Eigen::Isometry3d> soles;
  Eigen::Vector2d support = Eigen::Vector2d::Zero();
  for (int f : feet) {
    soles.push_back(rbd::frame_pose<Model>(ws, f));
    support += soles.back().translation().head<2>() / static_cast<double>(feet.size());
  }
  // Weights: the trunk's joints move both hands and no foot.
  Eigen::Matrix<double, nv, 1> weight = Eigen::Matrix<double, nv, 1>::Ones();
  weight.template segment<3>(3).setConstant(opt.trunk_weight);
  for (int j = 0; j < nj; ++j) {
    bool foot = false;
    int n_hands = 0;
    for (int f : feet) {
      rbd::frame_jacobian<Model>(ws, f, J);
      foot = foot || J.col(6 + j).norm() > 1e-12;
    }
    for (int g : grips) {
      rbd::frame_jacobian<Model>(ws, g, J);
      n_hands += J.col(6 + j).norm() > 1e-12;
    }
    if (!foot && n_hands == static_cast<int>(grips.size()) && grips.size() > 1) weight(6 + j) = opt.trunk_weight;
  }
  const Eigen::Matrix<double, nv, 1> inverse_weight = weight.cwiseInverse();
  Eigen::Matrix<double, nj, 1> lower, upper;
  for (int j = 0; j < nj; ++j) {
    lower(j) = opt.lower.empty() ? Model::joint_limits[j].lower : opt.lower[j];
    upper(j) = opt.upper.empty() ? Model::joint_limits[j].upper : opt.upper[j];
    q.s(j) = std::clamp(q.s(j), lower(j), upper(j));
  }
  // A straight knee is singular for lowering the hips: the search starts with the knees
  // (joints named so) bent `knee_start`, which the feet's task then takes up.
  for (int j = 0; j < nj; ++j) {
    const std::string_view name = Model::joint_names[j];
    if (name.find("nee") == std::string_view::npos) continue;
    if (std::abs(q.s(j)) >= opt.knee_start) continue;
    q.s(j) = upper(j) >= opt.knee_start ? opt.knee_start : std::max(lower(j), -opt.knee_start);
  }
  const int rows = 6 * static_cast<int>(feet.size()) + 3 * static_cast<int>(grips.size()) + (opt.balance ? 2 : 0);
  Eigen::MatrixXd T(rows, nv);
  Eigen::VectorXd e(rows);
  double residual = 0.0;
  for (int it = 0; it < opt.iterations; ++it) {
    rbd::forward_kinematics<Model>(q, ws);
    int r = 0;
    for (std::size_t k = 0; k < feet.size(); ++k) {
      const Eigen::Isometry3d X = rbd::frame_pose<Model>(ws, feet[k]);
      rbd::frame_jacobian<Model>(ws, feet[k], J);
      T.middleRows(r, 6) = J;
      e.segment<3>(r) = soles[k].translation() - X.translation();
      const Eigen::AngleAxisd aa(soles[k].linear() * X.linear().transpose());
      e.segment<3>(r + 3) = aa.angle() * aa.axis();
      r += 6;
    }
    for (std::size_t k = 0; k < grips.size(); ++k) {
      rbd::frame_jacobian<Model>(ws, grips[k], J);
      T.middleRows(r, 3) = J.template topRows<3>();
      e.segment<3>(r) = hands[k] - rbd::frame_position<Model>(ws, grips[k]);
      r += 3;
    }
    if (opt.balance) {
      rbd::centroidal_momentum_matrix<Model>(ws, A_G);
      T.middleRows(r, 2) = A_G.template topRows<2>() / Model::total_mass;
      e.segment<2>(r) = support - rbd::center_of_mass<Model>(ws).template head<2>();
    }
    residual = e.cwiseAbs().maxCoeff();
    if (residual < 1e-10) break;
    Eigen::Matrix<double, nv, 1> free_weight = inverse_weight, step;
    for (int pass = 0; pass <= nj; ++pass) {
      const Eigen::MatrixXd TW = T * free_weight.asDiagonal();
      const Eigen::MatrixXd G = TW * T.transpose() + opt.damping * Eigen::MatrixXd::Identity(rows, rows);
      step = TW.transpose() * G.ldlt().solve(e);
      bool held = false;
      for (int j = 0; j < nj; ++j) {
        if (free_weight(6 + j) == 0.0) continue;
        if ((q.s(j) <= lower(j) && step(6 + j) < 0.0) || (q.s(j) >= upper(j) && step(6 + j) > 0.0)) {
          free_weight(6 + j) = 0.0;
          held = true;
        }
      }
      if (!held) break;
    }
    const double longest = step.cwiseAbs().maxCoeff();
    if (longest > opt.max_step) step *= opt.max_step / longest;
    q.p_IB += step.template head<3>();
    const Eigen::Vector3d w = step.template segment<3>(3);
    if (w.norm() > 0.0) q.R_IB = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * q.R_IB;
    for (int j = 0; j < nj; ++j)
      q.s(j) = std::clamp(q.s(j) + step(6 + j), lower(j), upper(j));
  }
  if (!(residual <= opt.tolerance))
    throw std::runtime_error(std::string(agent == control::Agent::robot ? "the robot's" : "the person's") +
                             " posture: the feet, hands and balance tasks stay " +
                             std::to_string(residual) + " (m, rad) from being met");
  return q;
}

template <class S>
rbd::Configuration<typename S::Human> human_posture_at(const rbd::Configuration<typename S::Human>& q,
                                                       const std::vector<Eigen::Vector3d>& hands,
                                                       const PostureOptions& opt = {}) {
  return posture_at_handles<S, typename S::Human>(control::Agent::human, q, hands, opt);
}

template <class S>
rbd::Configuration<typename S::Robot> robot_posture_at(const rbd::Configuration<typename S::Robot>& q,
                                                       const std::vector<Eigen::Vector3d>& hands,
                                                       const PostureOptions& opt = {}) {
  return posture_at_handles<S, typename S::Robot>(control::Agent::robot, q, hands, opt);
}

}  // namespace ergolift::sim
