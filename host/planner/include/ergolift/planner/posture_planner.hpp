#pragma once
// The coupled static posture optimisation of the paper (Section III-B): for a box height,
// the robot's and the person's postures and contact wrenches that hold the box at that
// height with the smallest weighted static joint torques.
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
// Stages: first the reduced problem (SLSQP over the joints, the wrenches from a QP at each
// posture; below); when it does not end feasible, the full problem: a feasibility pass (LBFGS
// on the squared constraint residual), SLSQP, a Newton projection on the equalities, and
// AUGLAG+LBFGS when SLSQP does not end feasible. The constraints are always checked here,
// independently of NLopt's return code.
#include <nlopt.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ergolift/scenario/scenario.hpp"
#include "ergolift/control/contact_cone.hpp"
#include "ergolift/contract/contacts.hpp"
#include "ergolift/planner/static_agent.hpp"
#include "ergolift/planner/static_wrench_qp.hpp"
#include "ergolift/rbd/center_of_mass.hpp"

namespace ergolift::planner {

struct PlannerSettings {
  double torque_weight_robot = 1.0;   // planner_torque_weight_robot
  double torque_weight_human = 10.0;  // planner_torque_weight_human
  // Layout (the scenario has no placement): the box at x = y = 0 with the box frame's axes;
  // each agent's feet centred this far behind the midpoint of its handles, facing them.
  double robot_standoff = 0.30;  // m
  double human_standoff = 0.35;  // m
  double tolerance = 1e-6;       // accepted constraint residual (m, rad, N, N m)
  int max_evaluations = 3000;    // per NLopt stage
  // Constraint tolerance given to SLSQP and AUGLAG (scaled rows: m, rad, 100 N, 100 N m).
  // NLopt returns the best point it saw *within* this tolerance; SLSQP's iterates approach
  // the constraints only to about 1e-8, so with a tighter one it hands back its feasible
  // start however far it got (the cold posture at 0.35 m: cost 368 075 returned against
  // 16 969 reached). The projection afterwards brings the answer to `tolerance`.
  double nlopt_constraint_tolerance = 1e-7;
  // SLSQP over the postures alone first, the wrenches from the static wrench QP at each
  // posture (the reduced problem); the full problem only when that does not end feasible.
  bool reduced = true;
};

// Where the worst constraint is and by how much.
struct Residual {
  double value = 0.0;  // in the constraint's unit
  std::string constraint;
  std::string unit;
};

struct PostureResult {
  bool feasible = false;
  std::string message;      // what failed, when not feasible
  std::string stage;        // the stage that gave the posture
  double height = 0.0;
  Eigen::VectorXd x;        // the variables (feeds the next warm start)
  double cost = 0.0;        // 1/2 sum w |tau|^2
  double torque_norm_robot = 0.0, torque_norm_human = 0.0;  // |tau| (N m)
  Residual residual;        // the worst constraint residual
  Residual residual_geometric;  // the worst of the poses and joint limits (m, rad)
  int evaluations = 0;
  double seconds = 0.0;
};

template <class S>
class PosturePlanner {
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

  PosturePlanner(const scenario::Scenario& scenario, const PlannerSettings& settings)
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
    std::vector<int> fixed;
    for (int i = 0; i < nc; ++i)
      if (point_hold_[i])
        for (int k = 3; k < 6; ++k) fixed.push_back(6 * i + k);
    wrench_qp_.resize(nw, kEquilibriumRows, fixed, 19 * nc + 2 * n_torques);
    place(0.5);
    build_anchors();
  }

  const PlannerSettings& settings() const { return settings_; }
  static constexpr int variables() { return nx; }
  int equalities() const { return static_cast<int>(eq_rows_.size()); }
  static constexpr int n_torques = Robot::n_joints + Human::n_joints;
  int inequalities() const { return 19 * nc + 2 * n_torques; }

  // The nominal starting point at the current height: zero joints (clamped into the limits),
  // bases at the placement, the weight shared between the feet, the box between the hands.
  Eigen::VectorXd nominal_start() const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(nx);
    x.segment<3>(0) = p_nominal_[0];
    x.segment<3>(ixH) = p_nominal_[1];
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
                      2.0 * (-cone_d_[i](16)) * R_cone_[i].col(2);
      } else {
        const double m_agent = t.agent == control::Agent::robot ? Robot::total_mass : Human::total_mass;
        w.head<3>() = -gravity_ * (m_agent + 0.5 * m_box) / 2.0;
      }
      x.segment<6>(ixW + 6 * i) = w / w_scale;
    }
    return x;
  }

  // Solves for one box height, warm-started from `start` when given.
  PostureResult solve(double height, const Eigen::VectorXd* start = nullptr) {
    const auto t0 = std::chrono::steady_clock::now();
    place(height);
    PostureResult r;
    r.height = height;
    Eigen::VectorXd x = start ? *start : nominal_start();
    evaluations_ = 0;
    const bool ok = run_stages(x, r);
    r.x = x;
    finish(r);
    r.feasible = ok && r.residual.value <= settings_.tolerance;
    if (!r.feasible) {
      std::ostringstream m;
      m << "height " << height << " m: infeasible: " << r.residual.constraint << " violated by "
        << r.residual.value << " " << r.residual.unit;
      if (r.residual_geometric.value > settings_.tolerance &&
          r.residual_geometric.constraint != r.residual.constraint)
        m << ", " << r.residual_geometric.constraint << " off by " << r.residual_geometric.value
          << " " << r.residual_geometric.unit;
      r.message = m.str();
    }
    r.evaluations = evaluations_;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }

  // The feasibility stage alone from x0 (no cost): a feasible posture near x0, if any.
  PostureResult feasible_point(double height, Eigen::VectorXd x0) {
    place(height);
    evaluations_ = 0;
    PostureResult r;
    r.height = height;
    r.stage = "feasibility";
    clamp(x0);
    run_nlopt(NLOPT_LD_LBFGS, x0, true);
    project(x0);
    r.x = x0;
    finish(r);
    r.feasible = r.residual.value <= settings_.tolerance;
    if (!r.feasible) r.message = "no feasible point found: " + r.residual.constraint;
    r.evaluations = evaluations_;
    return r;
  }

  // ---- Independent evaluation (also used by the tests) -------------------------------------

  // Every constraint at x for the current height: the worst residual in SI units.
  Residual check(const Eigen::VectorXd& x) {
    evaluate(x.data());
    Residual worst;
    worst_geometric_ = Residual{};
    auto consider = [&](double v, const std::string& name, const char* unit) {
      if (v > worst.value) worst = Residual{v, name, unit};
      const std::string u(unit);
      if ((u == "m" || u == "rad") && v > worst_geometric_.value) worst_geometric_ = Residual{v, name, unit};
    };
    static const char* const cone_rows[19] = {
        "friction in x", "friction in x", "friction in y", "friction in y",
        "centre of pressure in y", "centre of pressure in y", "centre of pressure in x",
        "centre of pressure in x", "yaw torque (min)", "yaw torque (min)", "yaw torque (min)",
        "yaw torque (min)", "yaw torque (max)", "yaw torque (max)", "yaw torque (max)",
        "yaw torque (max)", "minimum normal force", "torsional friction",
        "torsional friction"};
    for (std::size_t k = 0; k < eq_rows_.size(); ++k)
      consider(std::abs(ceq_(k)) * eq_rows_[k].scale, eq_rows_[k].name, eq_rows_[k].unit);
    for (int i = 0; i < nc; ++i)
      for (int k = 0; k < 19; ++k)
        consider(cin_(19 * i + k) * w_scale,
                 std::string(S::contact_names[i]) + " contact wrench cone (" + cone_rows[k] + ")",
                 "N");
    for (int j = 0; j < n_torques; ++j) {
      const bool robot = j < Robot::n_joints;
      const std::string name = robot ? std::string("robot joint ") + std::string(Robot::joint_names[j])
                                     : std::string("human joint ") +
                                           std::string(Human::joint_names[j - Robot::n_joints]);
      consider(std::max(cin_(19 * nc + 2 * j), cin_(19 * nc + 2 * j + 1)) * w_scale,
               name + " effort limit", "N m");
    }
    for (int j = 0; j < Robot::n_joints; ++j)
      consider(bound_violation(x(6 + j), Robot::joint_limits[j]),
               "robot joint limit of " + std::string(Robot::joint_names[j]), "rad");
    for (int j = 0; j < Human::n_joints; ++j)
      consider(bound_violation(x(ixH + 6 + j), Human::joint_limits[j]),
               "human joint limit of " + std::string(Human::joint_names[j]), "rad");
    return worst;
  }

  // Decoded quantities at x (after evaluate/check at the same x).
  const AR& robot() const { return robot_; }
  const AH& human() const { return human_; }
  W6 wrench(const Eigen::VectorXd& x, int contact) const {
    return x.segment<6>(ixW + 6 * contact) * w_scale;
  }
  Eigen::VectorXd torques_robot() const { return QR_.tail(Robot::n_joints); }
  Eigen::VectorXd torques_human() const { return QH_.tail(Human::n_joints); }
  Eigen::Isometry3d box_pose() const { return X_box_; }
  Eigen::Isometry3d handle_pose(int contact) const { return X_handle_[contact]; }
  Eigen::Isometry3d foot_target(int contact) const { return X_foot_[contact]; }
  double cost(const Eigen::VectorXd& x) {
    evaluate(x.data());
    return cost_;
  }
  // The analytic gradients, exposed for the finite-difference test.
  const Eigen::VectorXd& cost_gradient() const { return grad_; }
  const Eigen::MatrixXd& equality_jacobian() const { return Jeq_; }
  const Eigen::VectorXd& equality_values() const { return ceq_; }
  void evaluate_at(const Eigen::VectorXd& x) { evaluate(x.data()); }
  // The reduced problem's cost at the posture x.head(ny), with the wrenches of the static
  // wrench QP, and its gradient (for the finite-difference test); NaN without equilibrium.
  double reduced_cost(const Eigen::VectorXd& x) {
    if (!has_equilibrium(x)) return std::numeric_limits<double>::quiet_NaN();
    return cost_reduced_;
  }
  const Eigen::Matrix<double, ny, 1>& reduced_gradient() const { return grad_reduced_; }
  // The anchored variables z of a posture (its joints, and the bases of agents without feet),
  // and the reduced cost as a function of them with its gradient (for the finite-difference
  // test); NaN without equilibrium.
  Eigen::VectorXd anchored_variables(const Eigen::VectorXd& x) const {
    Eigen::VectorXd z(z_to_y_.size());
    for (std::size_t k = 0; k < z_to_y_.size(); ++k) z(k) = x(z_to_y_[k]);
    return z;
  }
  double anchored_cost(const Eigen::VectorXd& z, const Eigen::VectorXd& wrench_seed) {
    w_reduced_ = wrench_seed;
    reduced_cached_ = false;
    z_cached_ = false;
    wrench_qp_.forget_warm_start();
    evaluate_anchored(z.data());
    return reduced_equilibrium_ ? cost_reduced_ : std::numeric_limits<double>::quiet_NaN();
  }
  const Eigen::VectorXd& anchored_gradient() const { return grad_z_; }
  // The posture that z gives (after anchored_cost()).
  const Eigen::Matrix<double, ny, 1>& anchored_posture() const { return y_of_z_; }
  void set_height(double h) { place(h); }

 private:
  struct Row {
    std::string name;
    const char* unit;
    double scale;  // SI value = scaled value * scale
  };

  static double bound_violation(double v, const rbd::JointLimits& l) {
    return std::max({0.0, l.lower - v, v - l.upper});
  }

  // Box pose, handle frames, feet targets and cones for a box height.
  void place(double height) {
    height_ = height;
    rbd::Configuration<Object> qo;
    qo.p_IB = Eigen::Vector3d(0, 0, height);
    rbd::Workspace<Object> wso;
    rbd::forward_kinematics<Object>(qo, wso);
    X_box_ = rbd::frame_pose<Object>(wso, 0);
    c_box_ = rbd::center_of_mass<Object>(wso);
    Eigen::Vector3d mid[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    int count[2] = {0, 0};
    for (int i = 0; i < nc; ++i) {
      const auto& t = S::contacts[i];
      if (t.kind != control::ContactKind::grasp) continue;
      X_handle_[i] = rbd::frame_pose<Object>(wso, t.object_frame);
      R_cone_[i] = X_handle_[i].linear() * R_handle_cone_[i];
      const int a = t.agent == control::Agent::robot ? 0 : 1;
      mid[a] += X_handle_[i].translation();
      ++count[a];
    }
    for (int a = 0; a < 2; ++a)
      if (count[a]) mid[a] /= count[a];
    Eigen::Vector3d u = mid[1] - mid[0];
    u.z() = 0;
    if (u.norm() < 1e-9) u = Eigen::Vector3d::UnitX();
    u.normalize();
    place_agent<Robot>(robot_, control::Agent::robot, std::atan2(u.y(), u.x()),
                       mid[0] - settings_.robot_standoff * u, p_nominal_[0]);
    place_agent<Human>(human_, control::Agent::human, std::atan2(-u.y(), -u.x()),
                       mid[1] + settings_.human_standoff * u, p_nominal_[1]);
    build_rows();
  }

  // Feet of one agent on the floor: facing yaw, centred below `centre`, spaced as at zero.
  template <class M, class A>
  void place_agent(A& agent, control::Agent who, double yaw, Eigen::Vector3d centre,
                   Eigen::Vector3d& p_nominal) {
    rbd::Configuration<M> q0;
    rbd::Workspace<M> ws0;
    rbd::forward_kinematics<M>(q0, ws0);
    Eigen::Vector3d mid = Eigen::Vector3d::Zero(), fwd = Eigen::Vector3d::Zero();
    int feet = 0;
    for (int i = 0; i < nc; ++i)
      if (S::contacts[i].agent == who && S::contacts[i].kind == control::ContactKind::foot) {
        const auto X = rbd::frame_pose<M>(ws0, S::contacts[i].frame);
        mid += X.translation();
        fwd += X.linear().col(0);
        ++feet;
      }
    double turn = yaw;
    if (feet) {
      mid /= feet;
      turn = yaw - std::atan2(fwd.y(), fwd.x());
    }
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    agent.R_nominal = Rz;
    centre.z() = 0.0;
    p_nominal = centre - Rz * mid;
    for (int i = 0; i < nc; ++i)
      if (S::contacts[i].agent == who && S::contacts[i].kind == control::ContactKind::foot) {
        const auto X = rbd::frame_pose<M>(ws0, S::contacts[i].frame);
        X_foot_[i].linear() = Rz * X.linear();
        X_foot_[i].translation() = p_nominal + Rz * X.translation();
        R_cone_[i] = X_foot_[i].linear();
      }
  }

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
    cin_.resize(19 * nc + 2 * n_torques);
    Jin_.setZero(19 * nc + 2 * n_torques, nx);
    for (int i = 0; i < nc; ++i) {
      Eigen::Matrix<double, 19, 6> C;
      control::rotate_cone(cone_local_[i], R_cone_[i], C);
      cone_I_[i] = C;
      Jin_.block(19 * i, ixW + 6 * i, 19, 6) = C;
    }
    cached_ = false;
    reduced_cached_ = false;
    wrench_qp_.forget_warm_start();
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
        ceq_.segment<3>(row) = X.translation() - X_foot_[i].translation();
        Jeq_.block(row, col, 3, nxa) = Jx.topRows(3);
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        Eigen::Matrix3d de = Eigen::Matrix3d::Zero();
        for (int a = 0; a < 3; ++a) {
          const Eigen::Vector3d ra = X.linear().col(a), ta = X_foot_[i].linear().col(a);
          e += 0.5 * ta.cross(ra);
          de += 0.5 * (ta.dot(ra) * Eigen::Matrix3d::Identity() - ra * ta.transpose());
        }
        ceq_.segment<3>(row + 3) = e;
        Jeq_.block(row + 3, col, 3, nxa) = de * Jx.bottomRows(3);
        row += 6;
      } else {
        ceq_.segment<3>(row) = X.translation() - X_handle_[i].translation();
        Jeq_.block(row, col, 3, nxa) = Jx.topRows(3);
        row += 3;
      }
    }
    // Agents' base rows and torques.
    auto agent_rows = [&](auto& agent, const auto& Q, const auto& dQ, int col, int nxa,
                          control::Agent who, double weight) {
      using A = std::decay_t<decltype(agent)>;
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
        grad_.segment<6>(ixW + 6 * i) -=
            cost_scale * weight * w_scale * J.template rightCols<A::n>() * tau;
        for (int j = 0; j < A::n; ++j)
          Jin_.row(t0 + 2 * j).segment<6>(ixW + 6 * i) = -J.col(6 + j).transpose();
      }
      for (int j = 0; j < A::n; ++j) Jin_.row(t0 + 2 * j + 1) = -Jin_.row(t0 + 2 * j);
      row += 6;
    };
    cost_ = 0.0;
    agent_rows(robot_, QR_, dQR_, 0, nxR, control::Agent::robot, settings_.torque_weight_robot);
    agent_rows(human_, QH_, dQH_, ixH, nxH, control::Agent::human, settings_.torque_weight_human);
    // Box: gravity plus the reactions of the hands, about the box's centre of mass.
    Eigen::Vector3d F = Object::total_mass * gravity_, M = Eigen::Vector3d::Zero();
    for (int i = 0; i < nc; ++i) {
      if (S::contacts[i].kind != control::ContactKind::grasp) continue;
      const W6 w = x.segment<6>(ixW + 6 * i) * w_scale;
      const Eigen::Vector3d r = X_handle_[i].translation() - c_box_;
      F -= w.head<3>();
      M -= r.cross(w.head<3>()) + w.tail<3>();
      Jeq_.block<3, 3>(row, ixW + 6 * i) = -Eigen::Matrix3d::Identity();
      Jeq_.block<3, 3>(row + 3, ixW + 6 * i) = -skew(r);
      Jeq_.block<3, 3>(row + 3, ixW + 6 * i + 3) = -Eigen::Matrix3d::Identity();
    }
    ceq_.segment<3>(row) = F / w_scale;
    ceq_.segment<3>(row + 3) = M / w_scale;
    row += 6;
    for (int i = 0; i < nc; ++i)
      cin_.template segment<19>(19 * i) = (cone_I_[i] * (x.segment<6>(ixW + 6 * i) * w_scale) - cone_d_[i]) / w_scale;
  }

  // ---- NLopt stages -------------------------------------------------------------------------

  static double f_cost(unsigned, const double* x, double* g, void* data) {
    auto* self = static_cast<PosturePlanner*>(data);
    self->evaluate(x);
    if (g) Eigen::Map<Eigen::VectorXd>(g, nx) = self->grad_;
    return self->cost_;
  }
  static void f_eq(unsigned m, double* res, unsigned, const double* x, double* g, void* data) {
    auto* self = static_cast<PosturePlanner*>(data);
    self->evaluate(x);
    Eigen::Map<Eigen::VectorXd>(res, m) = self->ceq_;
    if (g) Eigen::Map<Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(g, m, nx) = self->Jeq_;
  }
  static void f_in(unsigned m, double* res, unsigned, const double* x, double* g, void* data) {
    auto* self = static_cast<PosturePlanner*>(data);
    self->evaluate(x);
    Eigen::Map<Eigen::VectorXd>(res, m) = self->cin_;
    if (g) Eigen::Map<Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(g, m, nx) = self->Jin_;
  }
  static double f_residual(unsigned, const double* x, double* g, void* data) {
    auto* self = static_cast<PosturePlanner*>(data);
    self->evaluate(x);
    const Eigen::VectorXd vin = self->cin_.cwiseMax(0.0);
    if (g)
      Eigen::Map<Eigen::VectorXd>(g, nx) =
          self->Jeq_.transpose() * self->ceq_ + self->Jin_.transpose() * vin;
    return 0.5 * (self->ceq_.squaredNorm() + vin.squaredNorm());
  }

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

  double worst_scaled(const Eigen::VectorXd& x) {
    evaluate(x.data());
    return std::max(ceq_.cwiseAbs().maxCoeff(), cin_.maxCoeff());
  }

  void clamp(Eigen::VectorXd& x) const {
    std::vector<double> lb, ub;
    bounds(lb, ub);
    for (int k = 0; k < nx; ++k) x(k) = std::clamp(x(k), lb[k], ub[k]);
  }

  // Gauss-Newton projection onto the equalities (and the cone rows at or beyond their bound),
  // minimum-norm steps within the bounds: a variable that the step would push through its
  // bound (and every fixed one, such as a point hold's moment) is held, and the step is
  // recomputed on the others, so that clamping does not undo the projection.
  // With `poses_only`, onto the poses of feet and hands alone, moving the postures alone: the
  // reduced problem's feasibility stage.
  void project(Eigen::VectorXd& x, bool poses_only = false) {
    std::vector<double> lb, ub;
    bounds(lb, ub);
    for (int it = 0; it < 8; ++it) {
      evaluate(x.data());
      const double worst = poses_only ? ceq_.head(n_pose_rows_).cwiseAbs().maxCoeff() : worst_scaled(x);
      if (worst < 1e-11) return;
      std::vector<int> active;
      for (int k = 0; k < cin_.size() && !poses_only; ++k)
        if (cin_(k) > -1e-9) active.push_back(k);
      const int n_eq = poses_only ? n_pose_rows_ : static_cast<int>(ceq_.size());
      const int m = static_cast<int>(n_eq + active.size());
      Eigen::MatrixXd A(m, nx);
      Eigen::VectorXd b(m);
      A.topRows(n_eq) = Jeq_.topRows(n_eq);
      b.head(n_eq) = ceq_.head(n_eq);
      for (std::size_t a = 0; a < active.size(); ++a) {
        A.row(n_eq + a) = Jin_.row(active[a]);
        b(n_eq + a) = cin_(active[a]) + 1e-10;  // onto the bound, just inside
      }
      for (int k = 0; k < nx; ++k)
        if (lb[k] == ub[k] || (poses_only && k >= ny)) A.col(k).setZero();
      Eigen::VectorXd step;
      for (int pass = 0; pass < 2; ++pass) {
        const Eigen::MatrixXd AAt = A * A.transpose() + 1e-14 * Eigen::MatrixXd::Identity(m, m);
        step = A.transpose() * AAt.ldlt().solve(b);
        bool held = false;
        for (int k = 0; k < nx; ++k)
          if (step(k) != 0.0 && (x(k) - step(k) < lb[k] || x(k) - step(k) > ub[k])) {
            A.col(k).setZero();
            held = true;
          }
        if (!held) break;
      }
      x -= step;
      clamp(x);
    }
  }

  bool run_nlopt(nlopt_algorithm alg, Eigen::VectorXd& x, bool feasibility_only) {
    nlopt_opt opt = nlopt_create(alg, nx);
    std::vector<double> lb, ub;
    bounds(lb, ub);
    nlopt_set_lower_bounds(opt, lb.data());
    nlopt_set_upper_bounds(opt, ub.data());
    nlopt_set_maxeval(opt, settings_.max_evaluations);
    nlopt_opt local = nullptr;
    if (feasibility_only) {
      nlopt_set_min_objective(opt, &f_residual, this);
      nlopt_set_stopval(opt, 1e-20);
      nlopt_set_ftol_abs(opt, 1e-22);
      nlopt_set_xtol_rel(opt, 1e-12);
    } else {
      nlopt_set_min_objective(opt, &f_cost, this);
      const std::vector<double> teq(ceq_.size(), settings_.nlopt_constraint_tolerance),
          tin(cin_.size(), settings_.nlopt_constraint_tolerance);
      nlopt_add_equality_mconstraint(opt, ceq_.size(), &f_eq, this, teq.data());
      nlopt_add_inequality_mconstraint(opt, cin_.size(), &f_in, this, tin.data());
      nlopt_set_ftol_rel(opt, 1e-10);
      nlopt_set_xtol_rel(opt, 1e-9);
      if (alg == NLOPT_AUGLAG) {
        local = nlopt_create(NLOPT_LD_LBFGS, nx);
        nlopt_set_ftol_rel(local, 1e-12);
        nlopt_set_xtol_rel(local, 1e-12);
        nlopt_set_maxeval(local, settings_.max_evaluations);
        nlopt_set_local_optimizer(opt, local);
      }
    }
    double f = 0.0;
    std::vector<double> xv(x.data(), x.data() + nx);
    for (int k = 0; k < nx; ++k) xv[k] = std::clamp(xv[k], lb[k], ub[k]);
    const nlopt_result res = nlopt_optimize(opt, xv.data(), &f);
    nlopt_destroy(opt);
    if (local) nlopt_destroy(local);
    x = Eigen::Map<Eigen::VectorXd>(xv.data(), nx);
    return res > 0 || res == NLOPT_MAXEVAL_REACHED || res == NLOPT_ROUNDOFF_LIMITED;
  }

  // ---- The reduced problem: the postures alone ------------------------------------------------
  // Its variables are the postures y = x.head(ny); its equalities the poses of feet and hands;
  // its cost the optimal value of the static wrench QP at y (static_wrench_qp.hpp), which
  // carries the equilibrium, the cones and the effort limits. SLSQP runs on it with the anchor
  // feet eliminated (below): 51 variables and no inequality rows instead of 111 and 254 (the
  // paper scenario).
  // A posture where no wrench holds the agents (the QP infeasible) gets a cost far above any
  // optimum and no slope, so that SLSQP's line search steps back from it.
  static constexpr double kNoEquilibriumCost = 1e12;

  void evaluate_reduced(const double* yp) {
    Eigen::Map<const Eigen::Matrix<double, ny, 1>> y(yp);
    if (reduced_cached_ && y == y_cache_) return;
    reduced_cached_ = true;
    y_cache_ = y;
    Eigen::VectorXd x(nx);
    x << y, w_reduced_;
    evaluate(x.data(), false);
    wrench_hessian(H_w_);
    const qp::QpStatus status = wrench_qp_.solve(
        H_w_, grad_.tail(nw), Jeq_.block(n_pose_rows_, ixW, kEquilibriumRows, nw),
        ceq_.segment(n_pose_rows_, kEquilibriumRows), Jin_.rightCols(nw), cin_, w_reduced_);
    reduced_equilibrium_ = status == qp::QpStatus::optimal;
    if (!reduced_equilibrium_) {
      cost_reduced_ = kNoEquilibriumCost;
      grad_reduced_.setZero();
      return;
    }
    w_reduced_ = wrench_qp_.w();
    x.tail(nw) = w_reduced_;
    evaluate(x.data());
    cost_reduced_ = cost_ + wrench_qp_.regularization_value();
    grad_reduced_ = grad_.head(ny) +
                    Jeq_.block(n_pose_rows_, 0, kEquilibriumRows, ny).transpose() * wrench_qp_.y_eq() +
                    Jin_.leftCols(ny).transpose() * wrench_qp_.y_in();
  }

  // The Hessian of the cost in the (scaled) wrench variables at the current posture: the
  // torques are tau_a = g_a - sum_i J_i,jointsᵀ w_i w_scale for the contacts i of agent a.
  void wrench_hessian(Eigen::Matrix<double, nw, nw>& H) const {
    H.setZero();
    auto agent_block = [&](const auto& agent, control::Agent who, double weight) {
      using A = std::decay_t<decltype(agent)>;
      for (int i = 0; i < nc; ++i) {
        if (S::contacts[i].agent != who) continue;
        const auto Ji = agent.J_contact[agent_index_[i]].template rightCols<A::n>();
        for (int k = 0; k < nc; ++k) {
          if (S::contacts[k].agent != who) continue;
          const auto Jk = agent.J_contact[agent_index_[k]].template rightCols<A::n>();
          H.template block<6, 6>(6 * i, 6 * k).noalias() =
              (cost_scale * weight * w_scale * w_scale) * Ji * Jk.transpose();
        }
      }
    };
    agent_block(robot_, control::Agent::robot, settings_.torque_weight_robot);
    agent_block(human_, control::Agent::human, settings_.torque_weight_human);
  }

  bool has_equilibrium(const Eigen::VectorXd& x) {
    w_reduced_ = x.tail(nw);
    reduced_cached_ = false;
    wrench_qp_.forget_warm_start();
    evaluate_reduced(x.data());
    return reduced_equilibrium_;
  }

  // ---- The anchored reduced problem: the joints alone ------------------------------------------
  // Each agent with a foot keeps that foot (its first) on its floor pose by construction: its
  // base pose follows from its joints, X_IB = X_IF* X_BF(s)^-1, so that SLSQP runs without
  // the anchor's 6 variables and 6 pose rows per agent (51 variables and 24 rows instead of 63
  // and 36 on the paper scenario: its subproblem's Householder sweeps are most of a warm
  // posture's time). The derivatives follow from the implicit function theorem on the anchor's
  // pose rows c_a(b, s) = 0: db/ds = -(dc_a/db)^-1 dc_a/ds, with dc_a/db invertible at the
  // anchor (the identity in position and in the orientation error's rows).

  void build_anchors() {
    std::array<int, nc> pose_row{};
    int row = 0;
    for (int i = 0; i < nc; ++i) {
      pose_row[i] = row;
      row += S::contacts[i].kind == control::ContactKind::foot ? 6 : 3;
    }
    for (int a = 0; a < 2; ++a) {
      const control::Agent who = a == 0 ? control::Agent::robot : control::Agent::human;
      anchor_[a] = -1;
      for (int i = 0; i < nc && anchor_[a] < 0; ++i)
        if (S::contacts[i].agent == who && S::contacts[i].kind == control::ContactKind::foot)
          anchor_[a] = i;
      anchor_row_[a] = anchor_[a] >= 0 ? pose_row[anchor_[a]] : -1;
    }
    z_to_y_.clear();
    for (int k = 0; k < ny; ++k) {
      const int a = k < ixH ? 0 : 1;
      const int local = k - (a == 0 ? 0 : ixH);
      if (local < 6 && anchor_[a] >= 0) continue;
      z_to_y_.push_back(k);
    }
    z_rows_.clear();
    for (int r = 0; r < n_pose_rows_; ++r) {
      bool anchor_row = false;
      for (int a = 0; a < 2; ++a)
        anchor_row = anchor_row || (anchor_[a] >= 0 && r >= anchor_row_[a] && r < anchor_row_[a] + 6);
      if (!anchor_row) z_rows_.push_back(r);
    }
    grad_z_.resize(z_to_y_.size());
    ceq_z_.resize(z_rows_.size());
    Jeq_z_.resize(z_rows_.size(), z_to_y_.size());
  }

  // The base variables [p_IB; theta] of an agent whose anchor foot is at its floor pose.
  template <class M, class A>
  void anchored_base(const A& agent, int anchor, const double* s, double* base) const {
    rbd::Configuration<M> q;  // the base at the origin: frame poses relative to the base
    for (int j = 0; j < M::n_joints; ++j) q.s(j) = s[j];
    rbd::Workspace<M> ws;
    rbd::forward_kinematics<M>(q, ws);
    const Eigen::Isometry3d X_IB =
        X_foot_[anchor] * rbd::frame_pose<M>(ws, S::contacts[anchor].frame).inverse();
    const Eigen::AngleAxisd theta(Eigen::Matrix3d(X_IB.linear() * agent.R_nominal.transpose()));
    Eigen::Map<Eigen::Vector3d> p_IB(base), theta_IB(base + 3);
    p_IB = X_IB.translation();
    theta_IB = theta.angle() * theta.axis();
  }

  void evaluate_anchored(const double* zp) {
    const int n_z = static_cast<int>(z_to_y_.size());
    Eigen::Map<const Eigen::VectorXd> z(zp, n_z);
    if (z_cached_ && z == z_cache_) return;
    z_cached_ = true;
    z_cache_ = z;
    for (int k = 0; k < n_z; ++k) y_of_z_(z_to_y_[k]) = z(k);
    if (anchor_[0] >= 0) anchored_base<Robot>(robot_, anchor_[0], y_of_z_.data() + 6, y_of_z_.data());
    if (anchor_[1] >= 0)
      anchored_base<Human>(human_, anchor_[1], y_of_z_.data() + ixH + 6, y_of_z_.data() + ixH);
    evaluate_reduced(y_of_z_.data());
    // The pose rows' Jacobian in y (valid whatever the equilibrium: kinematics alone).
    Eigen::MatrixXd J_y = Jeq_.topLeftCorner(n_pose_rows_, ny);
    Eigen::VectorXd g_y = grad_reduced_;
    for (int a = 0; a < 2; ++a) {
      if (anchor_[a] < 0) continue;
      const int c = a == 0 ? 0 : ixH;
      const int n = (a == 0 ? nxR : nxH) - 6;
      const Eigen::Matrix<double, 6, 6> Jb = J_y.block<6, 6>(anchor_row_[a], c);
      const Eigen::MatrixXd D = -Jb.partialPivLu().solve(J_y.block(anchor_row_[a], c + 6, 6, n));
      g_y.segment(c + 6, n) += D.transpose() * g_y.segment<6>(c);
      J_y.middleCols(c + 6, n) += J_y.middleCols<6>(c) * D;
    }
    for (int k = 0; k < n_z; ++k) grad_z_(k) = g_y(z_to_y_[k]);
    for (std::size_t r = 0; r < z_rows_.size(); ++r) {
      ceq_z_(r) = ceq_(z_rows_[r]);
      for (int k = 0; k < n_z; ++k) Jeq_z_(r, k) = J_y(z_rows_[r], z_to_y_[k]);
    }
  }

  static double f_cost_anchored(unsigned, const double* z, double* g, void* data) {
    auto* self = static_cast<PosturePlanner*>(data);
    self->evaluate_anchored(z);
    if (g) Eigen::Map<Eigen::VectorXd>(g, self->grad_z_.size()) = self->grad_z_;
    return self->cost_reduced_;
  }
  static void f_eq_anchored(unsigned m, double* res, unsigned n, const double* z, double* g,
                            void* data) {
    auto* self = static_cast<PosturePlanner*>(data);
    self->evaluate_anchored(z);  // the pose rows do not depend on the wrenches
    Eigen::Map<Eigen::VectorXd>(res, m) = self->ceq_z_;
    if (g) Eigen::Map<Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(g, m, n) = self->Jeq_z_;
  }

  // SLSQP on the anchored reduced problem from x's posture (its anchor feet on their floor
  // poses; its wrenches seed the QP); x gets the answer with its optimal wrenches. False when
  // the QP has no equilibrium at the answer.
  bool run_reduced(Eigen::VectorXd& x) {
    w_reduced_ = x.tail(nw);
    reduced_cached_ = false;
    z_cached_ = false;
    wrench_qp_.forget_warm_start();
    const int n_z = static_cast<int>(z_to_y_.size());
    const int m = static_cast<int>(z_rows_.size());
    nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, n_z);
    std::vector<double> lb_y, ub_y, lb(n_z), ub(n_z);
    bounds(lb_y, ub_y);
    for (int k = 0; k < n_z; ++k) {
      lb[k] = lb_y[z_to_y_[k]];
      ub[k] = ub_y[z_to_y_[k]];
    }
    nlopt_set_lower_bounds(opt, lb.data());
    nlopt_set_upper_bounds(opt, ub.data());
    nlopt_set_maxeval(opt, settings_.max_evaluations);
    nlopt_set_min_objective(opt, &f_cost_anchored, this);
    const std::vector<double> teq(m, settings_.nlopt_constraint_tolerance);
    nlopt_add_equality_mconstraint(opt, m, &f_eq_anchored, this, teq.data());
    nlopt_set_ftol_rel(opt, 1e-10);
    nlopt_set_xtol_rel(opt, 1e-9);
    const Eigen::VectorXd z0 = anchored_variables(x);
    std::vector<double> zv(z0.data(), z0.data() + n_z);
    for (int k = 0; k < n_z; ++k) zv[k] = std::clamp(zv[k], lb[k], ub[k]);
    double f = 0.0;
    nlopt_optimize(opt, zv.data(), &f);
    nlopt_destroy(opt);
    evaluate_anchored(zv.data());
    x.head(ny) = y_of_z_;
    x.tail(nw) = w_reduced_;
    return reduced_equilibrium_;
  }

  bool run_stages(Eigen::VectorXd& x, PostureResult& r) {
    // The reduced problem: its feasibility stage places the feet and hands (the wrench QP
    // then finds the equilibrium, or says there is none), then SLSQP.
    if (settings_.reduced) {
      Eigen::VectorXd x_reduced = x;
      project(x_reduced, true);
      // Where the wrench QP has no equilibrium there (a cold start: the nominal posture), the
      // full problem's feasibility stage gives the start.
      if (!has_equilibrium(x_reduced)) {
        x_reduced = x;
        run_nlopt(NLOPT_LD_LBFGS, x_reduced, true);
        project(x_reduced);
      }
      if (run_reduced(x_reduced)) {
        project(x_reduced);
        if (check(x_reduced).value <= settings_.tolerance) {
          x = x_reduced;
          r.stage = "reduced";
          return true;
        }
      }
    }
    // The full problem. Feasibility first, unless the start already is feasible.
    if (worst_scaled(x) > 1e-8) {
      run_nlopt(NLOPT_LD_LBFGS, x, true);
      project(x);
    }
    Eigen::VectorXd x_slsqp = x;
    run_nlopt(NLOPT_LD_SLSQP, x_slsqp, false);
    project(x_slsqp);
    if (check(x_slsqp).value <= settings_.tolerance) {
      x = x_slsqp;
      r.stage = "slsqp";
      return true;
    }
    Eigen::VectorXd x_aug = x;
    run_nlopt(NLOPT_AUGLAG, x_aug, false);
    project(x_aug);
    if (check(x_aug).value <= settings_.tolerance) {
      x = x_aug;
      r.stage = "auglag";
      return true;
    }
    // Report the less infeasible of the two.
    x = worst_scaled(x_aug) < worst_scaled(x_slsqp) ? x_aug : x_slsqp;
    r.stage = "none";
    return false;
  }

  void finish(PostureResult& r) {
    r.residual = check(r.x);
    r.residual_geometric = worst_geometric_;
    r.cost = cost_ / cost_scale;
    r.torque_norm_robot = QR_.tail(Robot::n_joints).norm();
    r.torque_norm_human = QH_.tail(Human::n_joints).norm();
  }

  PlannerSettings settings_;
  Eigen::Vector3d gravity_;
  AR robot_;
  AH human_;
  std::array<int, nc> agent_index_{};
  std::array<control::ConeMatrix, nc> cone_local_;
  std::array<control::ConeVector, nc> cone_d_;
  std::array<Eigen::Matrix<double, 19, 6>, nc> cone_I_;
  std::array<Eigen::Matrix3d, nc> R_handle_cone_, R_cone_;
  std::array<bool, nc> point_hold_{};
  std::array<Eigen::Isometry3d, nc> X_handle_, X_foot_;
  Eigen::Isometry3d X_box_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d c_box_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_nominal_[2];
  double height_ = 0.0;
  std::vector<Row> eq_rows_;
  Residual worst_geometric_;

  bool cached_ = false, cached_derivatives_ = false;
  Eigen::VectorXd x_cache_;
  int n_pose_rows_ = 0;
  StaticWrenchQp wrench_qp_;
  bool reduced_cached_ = false, reduced_equilibrium_ = false;
  Eigen::Matrix<double, ny, 1> y_cache_, grad_reduced_;
  Eigen::VectorXd w_reduced_;
  Eigen::Matrix<double, nw, nw> H_w_;
  // The anchored problem (build_anchors()): per agent its anchor foot contact (-1: none) and
  // that contact's first pose row; the y index of each z variable; the pose rows it keeps.
  std::array<int, 2> anchor_{-1, -1}, anchor_row_{-1, -1};
  std::vector<int> z_to_y_, z_rows_;
  bool z_cached_ = false;
  Eigen::VectorXd z_cache_, grad_z_, ceq_z_;
  Eigen::MatrixXd Jeq_z_;
  Eigen::Matrix<double, ny, 1> y_of_z_ = Eigen::Matrix<double, ny, 1>::Zero();
  double cost_reduced_ = 0.0;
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
