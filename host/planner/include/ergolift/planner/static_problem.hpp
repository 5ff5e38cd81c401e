#pragma once
// The coupled static problem of the paper (Section III-B): for a box height, the robot's and
// the person's postures and contact wrenches that hold the box at that height with the
// smallest weighted static joint torques. This file holds what every problem form shares:
// the contacts and their wrench cones from the scenario, the layout for a height
// (placement.hpp), the names of the constraint rows, and the evaluation of the cost, the
// constraints and their exact gradients at a point. The full problem (full_problem.hpp) is
// this evaluation handed to NLopt; the reduced and anchored problems (reduced_problem.hpp,
// anchored_problem.hpp) build on it.
//
// Variables x = [robot (6 + n_R) | human (6 + n_H) | contact wrenches (6 per contact) / w_scale]
//   agent: base position, base rotation vector about the nominal placement, joint positions;
//   wrench of contact i: [f; tau] applied to the agent at its contact frame origin, inertial axes.
// Equalities: each foot's sole frame at its floor pose (position and orientation), each hand
//   frame's origin at its handle (position only: the robot's 4-joint arms cannot also reach the
//   handle's orientation), base rows of each agent's static dynamics, the box's static
//   equilibrium at its fixed pose.
// Inequalities: every contact wrench inside its contact wrench cone (friction, centre of
//   pressure, torsion, minimum normal force / grasp compression); every static joint torque
//   within the joint's effort limit; joint position limits as bounds.
// Cost: 1/2 (w_R |tau_R|^2 + w_H |tau_H|^2), the static joint torques of both agents.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "ergolift/scenario/scenario.hpp"
#include "ergolift/control/contact_cone.hpp"
#include "ergolift/contract/contacts.hpp"
#include "ergolift/planner/placement.hpp"
#include "ergolift/planner/planner_settings.hpp"
#include "ergolift/planner/static_agent.hpp"

namespace ergolift::planner {

template <class S>
class StaticProblem {
 public:
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  using Object = typename S::Object;
  using AR = StaticAgent<Robot>;
  using AH = StaticAgent<Human>;
  using W6 = Eigen::Matrix<double, 6, 1>;
  static constexpr int nc = S::n_contacts;
  static constexpr int nxR = AR::nx, nxH = AH::nx;
  static constexpr int ixH = nxR, ixW = nxR + nxH;
  static constexpr int nx = nxR + nxH + 6 * nc;
  static constexpr int ny = nxR + nxH;  // the postures: the reduced problem's variables
  static constexpr int nw = 6 * nc;
  static constexpr double w_scale = 100.0;  // N per wrench variable
  static constexpr double cost_scale = 1e-3;
  // The equalities end with the static equilibrium of robot, human and box (6 rows each); the
  // rows before them are the poses of feet and hands.
  static constexpr int kEquilibriumRows = 18;
  static constexpr int n_torques = Robot::n_joints + Human::n_joints;
  // 19 cone rows per contact, then two effort rows per joint.
  static constexpr int n_inequalities = 19 * nc + 2 * n_torques;

  // An equality row: its name and unit for the residual check.
  struct Row {
    std::string name;
    const char* unit;
    double scale;  // SI value = scaled value * scale
  };

  // The contacts must be the kernels' (same number, same names); their cone parameters come
  // from the scenario. The scenario's planner_torque_weight_* parameters override the
  // settings' weights. Placed at a box height of 0.5 m until place() is called.
  StaticProblem(const scenario::Scenario& scenario, const PlannerSettings& settings)
      : settings_(settings), gravity_(scenario.gravity) {
    if (static_cast<int>(scenario.contacts.size()) != nc)
      throw ergolift::InputError(scenario.path + ": contacts: " +
                                std::to_string(scenario.contacts.size()) +
                                " contacts where the kernels have " + std::to_string(nc));
    for (int i = 0; i < nc; ++i) {
      const auto& c = scenario.contacts[i];
      if (c.name != S::contact_names[i])
        throw ergolift::InputError(scenario.path + ": contacts[" + std::to_string(i) + "].name: '" +
                                  c.name + "' where the kernels have '" +
                                  std::string(S::contact_names[i]) + "'");
      control::contact_cone(control::cone_parameters(c), cone_local_[i], cone_d_[i]);
      R_handle_cone_[i] = control::R_handle_cone(c);
      point_hold_[i] = c.kind == control::ContactKind::grasp && c.point_hold;
      const auto& t = S::contacts[i];
      agent_index_[i] = t.agent == control::Agent::robot ? robot_.add_contact(t.frame)
                                                          : human_.add_contact(t.frame);
    }
    for (const char* key : {"planner_torque_weight_robot", "planner_torque_weight_human"})
      if (scenario.parameters.count(key)) {
        const double v = scenario.parameter(key);
        if (!(v >= 0.0) || !std::isfinite(v))
          throw ergolift::InputError(scenario.path + ": parameters." + key + ": " +
                                    std::to_string(v) + " is not a non-negative weight");
        (std::string(key).find("robot") != std::string::npos ? settings_.torque_weight_robot
                                                             : settings_.torque_weight_human) = v;
      }
    place(0.5);
  }

  // The settings with the scenario's weights.
  const PlannerSettings& settings() const { return settings_; }

  // Box pose, handle frames, feet targets and cones for a box height; drops the cached
  // evaluation.
  void place(double height) {
    placement_.place(height, R_handle_cone_, settings_.robot_standoff, settings_.human_standoff);
    robot_.R_nominal = placement_.R_nominal[0];
    human_.R_nominal = placement_.R_nominal[1];
    build_rows();
  }
  const Placement<S>& placement() const { return placement_; }

  // The nominal starting point at the current height: zero joints (clamped into the limits),
  // bases at the placement, the weight shared between the feet, the box between the hands.
  Eigen::VectorXd nominal_start() const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(nx);
    x.segment<3>(0) = placement_.p_nominal[0];
    x.segment<3>(ixH) = placement_.p_nominal[1];
    for (int j = 0; j < Robot::n_joints; ++j)
      x(6 + j) = std::clamp(0.0, Robot::joint_limits[j].lower, Robot::joint_limits[j].upper);
    for (int j = 0; j < Human::n_joints; ++j)
      x(ixH + 6 + j) = std::clamp(0.0, Human::joint_limits[j].lower, Human::joint_limits[j].upper);
    const double m_box = Object::total_mass;
    int n_grasps = 0;
    for (int i = 0; i < nc; ++i) n_grasps += S::contacts[i].kind == control::ContactKind::grasp;
    for (int i = 0; i < nc; ++i) {
      W6 w = W6::Zero();
      const auto& t = S::contacts[i];
      if (t.kind == control::ContactKind::grasp) {
        w.head<3>() = gravity_ * m_box / n_grasps +
                      2.0 * (-cone_d_[i](16)) * placement_.R_cone[i].col(2);
      } else {
        const double m_agent = t.agent == control::Agent::robot ? Robot::total_mass : Human::total_mass;
        w.head<3>() = -gravity_ * (m_agent + 0.5 * m_box) / 2.0;
      }
      x.segment<6>(ixW + 6 * i) = w / w_scale;
    }
    return x;
  }

  // All values and gradients at x (cached on x). Without `posture_derivatives` the columns of
  // the postures in the equilibrium and effort rows and in the cost gradient are zero: the
  // static wrench QP needs only the wrench columns, and the derivative of the generalised
  // forces is the dearest part of an evaluation.
  void evaluate(const double* xp, bool posture_derivatives = true) {
    Eigen::Map<const Eigen::VectorXd> x(xp, nx);
    if (cached_ && x == x_cache_ && (cached_derivatives_ || !posture_derivatives)) return;
    ++evaluations_;
    // The kinematics depend on the postures alone: the reduced problem evaluates each posture
    // twice, with the QP's wrenches the second time.
    const bool same_posture = cached_ && x.head(ny) == x_cache_.head(ny);
    x_cache_ = x;
    cached_ = true;
    cached_derivatives_ = posture_derivatives;
    if (!same_posture) {
      robot_.update(xp);
      human_.update(xp + ixH);
    }
    std::array<W6, AR::kMaxContacts> wR{};
    std::array<W6, AH::kMaxContacts> wH{};
    for (int i = 0; i < nc; ++i) {
      const W6 w = x.segment<6>(ixW + 6 * i) * w_scale;
      (S::contacts[i].agent == control::Agent::robot ? wR[agent_index_[i]] : wH[agent_index_[i]]) = w;
    }
    robot_.generalised_forces(wR, QR_);
    human_.generalised_forces(wH, QH_);
    if (posture_derivatives) {
      robot_.generalised_force_derivative(gravity_, wR, dQR_);
      human_.generalised_force_derivative(gravity_, wH, dQH_);
    } else {
      dQR_.setZero();
      dQH_.setZero();
    }

    Jeq_.setZero();
    grad_.setZero(nx);
    int row = evaluate_pose_rows();
    cost_ = 0.0;
    row = evaluate_agent_rows(robot_, QR_, dQR_, 0, nxR, control::Agent::robot,
                              settings_.torque_weight_robot, row);
    row = evaluate_agent_rows(human_, QH_, dQH_, ixH, nxH, control::Agent::human,
                              settings_.torque_weight_human, row);
    evaluate_box_rows(x, row);
    for (int i = 0; i < nc; ++i)
      cin_.template segment<19>(19 * i) = (cone_I_[i] * (x.segment<6>(ixW + 6 * i) * w_scale) - cone_d_[i]) / w_scale;
  }

  // The values of the last evaluate(), in the solver's scaling: the cost (times cost_scale)
  // and its gradient, the equalities c_eq = 0 and the inequalities c_in <= 0 with their
  // Jacobians.
  double cost() const { return cost_; }
  const Eigen::VectorXd& gradient() const { return grad_; }
  const Eigen::VectorXd& ceq() const { return ceq_; }
  const Eigen::MatrixXd& Jeq() const { return Jeq_; }
  const Eigen::VectorXd& cin() const { return cin_; }
  const Eigen::MatrixXd& Jin() const { return Jin_; }
  // Each agent's generalised forces at the last evaluate(): base rows, then joint torques.
  const typename AR::Vel& forces_robot() const { return QR_; }
  const typename AH::Vel& forces_human() const { return QH_; }
  const AR& robot() const { return robot_; }
  const AH& human() const { return human_; }
  // Contact i's index among its agent's contacts.
  int agent_index(int contact) const { return agent_index_[contact]; }
  // A point hold's wrench has no moment (its variables are fixed at zero).
  bool point_hold(int contact) const { return point_hold_[contact]; }
  // The equality rows: first the n_pose_rows() poses of feet and hands, then the
  // kEquilibriumRows equilibrium rows.
  const std::vector<Row>& equality_rows() const { return eq_rows_; }
  int n_pose_rows() const { return n_pose_rows_; }
  // Evaluations since the last reset (cache hits not counted).
  int evaluations() const { return evaluations_; }
  void reset_evaluations() { evaluations_ = 0; }

  void bounds(std::vector<double>& lb, std::vector<double>& ub) const {
    lb.assign(nx, -HUGE_VAL);
    ub.assign(nx, HUGE_VAL);
    for (int a = 0; a < 2; ++a) {
      const int c = a == 0 ? 0 : ixH;
      for (int k = 3; k < 6; ++k) {  // rotation vector about the nominal: less than a half turn
        lb[c + k] = -2.5;
        ub[c + k] = 2.5;
      }
    }
    for (int i = 0; i < nc; ++i)  // a point hold transmits no moment
      if (point_hold_[i])
        for (int k = 3; k < 6; ++k) lb[ixW + 6 * i + k] = ub[ixW + 6 * i + k] = 0.0;
    for (int j = 0; j < Robot::n_joints; ++j) {
      lb[6 + j] = Robot::joint_limits[j].lower;
      ub[6 + j] = Robot::joint_limits[j].upper;
    }
    for (int j = 0; j < Human::n_joints; ++j) {
      lb[ixH + 6 + j] = Human::joint_limits[j].lower;
      ub[ixH + 6 + j] = Human::joint_limits[j].upper;
    }
  }

  void clamp(Eigen::VectorXd& x) const {
    std::vector<double> lb, ub;
    bounds(lb, ub);
    for (int k = 0; k < nx; ++k) x(k) = std::clamp(x(k), lb[k], ub[k]);
  }

  // The worst constraint at x in the scaled rows (evaluates at x).
  double worst_scaled(const Eigen::VectorXd& x) {
    evaluate(x.data());
    return std::max(ceq_.cwiseAbs().maxCoeff(), cin_.maxCoeff());
  }

 private:
  void build_rows() {
    eq_rows_.clear();
    for (int i = 0; i < nc; ++i) {
      const std::string n(S::contact_names[i]);
      if (S::contacts[i].kind == control::ContactKind::foot) {
        for (const char* a : {"x", "y", "z"}) eq_rows_.push_back({n + " sole position " + a, "m", 1.0});
        for (const char* a : {"x", "y", "z"})
          eq_rows_.push_back({n + " sole orientation about " + std::string(a), "rad", 1.0});
      } else {
        for (const char* a : {"x", "y", "z"})
          eq_rows_.push_back({n + " position at the handle " + std::string(a), "m", 1.0});
      }
    }
    const char* parts[6] = {"force x", "force y", "force z", "moment x", "moment y", "moment z"};
    const char* units[6] = {"N", "N", "N", "N m", "N m", "N m"};
    for (const char* agent : {"robot", "human", "box"})
      for (int k = 0; k < 6; ++k)
        eq_rows_.push_back({std::string(agent) + " static equilibrium " + parts[k], units[k], w_scale});
    const int m = static_cast<int>(eq_rows_.size());
    n_pose_rows_ = m - kEquilibriumRows;
    ceq_.resize(m);
    Jeq_.resize(m, nx);
    cin_.resize(n_inequalities);
    Jin_.setZero(n_inequalities, nx);
    for (int i = 0; i < nc; ++i) {
      Eigen::Matrix<double, 19, 6> C;
      control::rotate_cone(cone_local_[i], placement_.R_cone[i], C);
      cone_I_[i] = C;
      Jin_.block(19 * i, ixW + 6 * i, 19, 6) = C;
    }
    cached_ = false;
  }

  // The pose rows of feet and hands (kinematics alone); returns the next row.
  int evaluate_pose_rows() {
    int row = 0;
    for (int i = 0; i < nc; ++i) {
      const auto& t = S::contacts[i];
      const bool is_robot = t.agent == control::Agent::robot;
      const int col = is_robot ? 0 : ixH;
      const int k = agent_index_[i];
      const Eigen::Isometry3d X = is_robot ? robot_.X_contact[k] : human_.X_contact[k];
      Eigen::MatrixXd J = is_robot ? Eigen::MatrixXd(robot_.J_contact[k]) : Eigen::MatrixXd(human_.J_contact[k]);
      const int nxa = is_robot ? nxR : nxH;
      Eigen::MatrixXd Jx(6, nxa);
      if (is_robot) robot_.to_variables(J, Jx); else human_.to_variables(J, Jx);
      if (t.kind == control::ContactKind::foot) {
        const Eigen::Isometry3d& X_foot = placement_.X_foot[i];
        ceq_.segment<3>(row) = X.translation() - X_foot.translation();
        Jeq_.block(row, col, 3, nxa) = Jx.topRows(3);
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
        for (int a = 0; a < 3; ++a) {
          const Eigen::Vector3d ra = X.linear().col(a), ta = X_foot.linear().col(a);
          e += 0.5 * ta.cross(ra);
          de += 0.5 * (ta.dot(ra) * Eigen::Matrix3d::Identity() - ra * ta.transpose());
        }
        ceq_.segment<3>(row + 3) = e;
        Jeq_.block(row + 3, col, 3, nxa) = de * Jx.bottomRows(3);
        row += 6;
      } else {
        ceq_.segment<3>(row) = X.translation() - placement_.X_handle[i].translation();
        Jeq_.block(row, col, 3, nxa) = Jx.topRows(3);
        row += 3;
      }
    }
    return row;
  }

  // One agent's base rows (its equilibrium), its share of the cost and its effort rows, from
  // its generalised forces Q and their derivative dQ; returns the next equality row.
  template <class A, class VQ, class MdQ>
  int evaluate_agent_rows(A& agent, const VQ& Q, const MdQ& dQ, int col, int nxa,
                          control::Agent who, double weight, int row) {
    Eigen::MatrixXd dQx(A::nv, nxa);
    agent.to_variables(dQ, dQx);
    ceq_.segment<6>(row) = Q.template head<6>() / w_scale;
    Jeq_.block(row, col, 6, nxa) = dQx.topRows(6) / w_scale;
    const auto tau = Q.template tail<A::n>();
    cost_ += 0.5 * cost_scale * weight * tau.squaredNorm();
    grad_.segment(col, nxa) += cost_scale * weight * dQx.bottomRows(A::n).transpose() * tau;
    // Effort limits: rows 2j (tau_j <= effort) and 2j + 1 (-tau_j <= effort).
    const int t0 = 19 * nc + 2 * (who == control::Agent::robot ? 0 : Robot::n_joints);
    for (int j = 0; j < A::n; ++j) {
      const double effort = A::AgentModel::joint_limits[j].effort;
      cin_(t0 + 2 * j) = (tau(j) - effort) / w_scale;
      cin_(t0 + 2 * j + 1) = (-tau(j) - effort) / w_scale;
      Jin_.row(t0 + 2 * j).setZero();
      Jin_.row(t0 + 2 * j).segment(col, nxa) = dQx.row(6 + j) / w_scale;
    }
    for (int i = 0; i < nc; ++i) {
      if (S::contacts[i].agent != who) continue;
      const auto& J = agent.J_contact[agent_index_[i]];
      Jeq_.block(row, ixW + 6 * i, 6, 6) = -J.template leftCols<6>().transpose();
      grad_.template segment<6>(ixW + 6 * i) -=
          cost_scale * weight * w_scale * J.template rightCols<A::n>() * tau;
      for (int j = 0; j < A::n; ++j)
        Jin_.row(t0 + 2 * j).template segment<6>(ixW + 6 * i) = -J.col(6 + j).transpose();
    }
    for (int j = 0; j < A::n; ++j) Jin_.row(t0 + 2 * j + 1) = -Jin_.row(t0 + 2 * j);
    return row + 6;
  }

  // The box's equilibrium rows: gravity plus the reactions of the hands, about the box's
  // centre of mass.
  void evaluate_box_rows(const Eigen::Map<const Eigen::VectorXd>& x, int row) {
    Eigen::Vector3d F = Object::total_mass * gravity_, M = Eigen::Vector3d::Zero();
    for (int i = 0; i < nc; ++i) {
      if (S::contacts[i].kind != control::ContactKind::grasp) continue;
      const W6 w = x.segment<6>(ixW + 6 * i) * w_scale;
      const Eigen::Vector3d r = placement_.X_handle[i].translation() - placement_.c_box;
      F -= w.head<3>();
      M -= r.cross(w.head<3>()) + w.tail<3>();
      Jeq_.block<3, 3>(row, ixW + 6 * i) = -Eigen::Matrix3d::Identity();
      Jeq_.block<3, 3>(row + 3, ixW + 6 * i) = -skew(r);
      Jeq_.block<3, 3>(row + 3, ixW + 6 * i + 3) = -Eigen::Matrix3d::Identity();
    }
    ceq_.segment<3>(row) = F / w_scale;
    ceq_.segment<3>(row + 3) = M / w_scale;
  }

  PlannerSettings settings_;
  Eigen::Vector3d gravity_;
  AR robot_;
  AH human_;
  std::array<int, nc> agent_index_{};
  std::array<control::ConeMatrix, nc> cone_local_;
  std::array<control::ConeVector, nc> cone_d_;
  std::array<Eigen::Matrix<double, 19, 6>, nc> cone_I_;
  std::array<Eigen::Matrix3d, nc> R_handle_cone_;
  std::array<bool, nc> point_hold_{};
  Placement<S> placement_;
  std::vector<Row> eq_rows_;
  int n_pose_rows_ = 0;

  bool cached_ = false, cached_derivatives_ = false;
  Eigen::VectorXd x_cache_;
  int evaluations_ = 0;
  typename AR::Vel QR_;
  typename AH::Vel QH_;
  Eigen::Matrix<double, AR::nv, AR::nv> dQR_;
  Eigen::Matrix<double, AH::nv, AH::nv> dQH_;
  double cost_ = 0.0;
  Eigen::VectorXd grad_;
  Eigen::VectorXd ceq_, cin_;
  Eigen::MatrixXd Jeq_, Jin_;
};

}  // namespace ergolift::planner
