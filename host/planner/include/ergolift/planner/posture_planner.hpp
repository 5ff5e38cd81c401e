#pragma once
// The posture planner: for a box height, the robot's and the person's postures and contact
// wrenches that hold the box at that height with the smallest weighted static joint torques
// (the coupled static optimisation of the paper, Section III-B). This is the interface the
// sweep (sweep.hpp), `ergolift plan`, the tests and the benchmark use; the parts live in
//   static_problem.hpp   the problem: variables, constraints, cost, their evaluation
//   placement.hpp        the layout of box and agents for a height
//   reduced_problem.hpp  the postures alone, the wrenches from the static wrench QP
//   anchored_problem.hpp the joints alone, the bases fixed by the feet (SLSQP)
//   full_problem.hpp     postures and wrenches together (NLopt)
//   solve_stages.hpp     which form runs when
//   projection.hpp       Gauss-Newton onto the constraints after each stage
//   residual_check.hpp   every constraint checked in SI units
#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "ergolift/scenario/scenario.hpp"
#include "ergolift/planner/anchored_problem.hpp"
#include "ergolift/planner/full_problem.hpp"
#include "ergolift/planner/planner_settings.hpp"
#include "ergolift/planner/posture_result.hpp"
#include "ergolift/planner/projection.hpp"
#include "ergolift/planner/reduced_problem.hpp"
#include "ergolift/planner/residual_check.hpp"
#include "ergolift/planner/solve_stages.hpp"
#include "ergolift/planner/static_problem.hpp"

namespace ergolift::planner {

template <class S>
class PosturePlanner {
 public:
  using Problem = StaticProblem<S>;
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  using Object = typename S::Object;
  using AR = typename Problem::AR;
  using AH = typename Problem::AH;
  using W6 = typename Problem::W6;
  static constexpr int nc = Problem::nc;
  static constexpr int nxR = Problem::nxR, nxH = Problem::nxH;
  static constexpr int ixH = Problem::ixH, ixW = Problem::ixW;
  static constexpr int nx = Problem::nx;
  static constexpr int ny = Problem::ny;  // the postures: the reduced problem's variables
  static constexpr int nw = Problem::nw;
  static constexpr double w_scale = Problem::w_scale;
  static constexpr double cost_scale = Problem::cost_scale;
  static constexpr int kEquilibriumRows = Problem::kEquilibriumRows;
  static constexpr int n_torques = Problem::n_torques;

  PosturePlanner(const scenario::Scenario& scenario, const PlannerSettings& settings)
      : problem_(scenario, settings) {}
  PosturePlanner(const PosturePlanner&) = delete;
  PosturePlanner& operator=(const PosturePlanner&) = delete;

  // The settings with the scenario's torque weights.
  const PlannerSettings& settings() const { return problem_.settings(); }
  static constexpr int variables() { return nx; }
  int equalities() const { return static_cast<int>(problem_.equality_rows().size()); }
  int inequalities() const { return Problem::n_inequalities; }

  // The nominal starting point at the current height (static_problem.hpp).
  Eigen::VectorXd nominal_start() const { return problem_.nominal_start(); }

  // Solves for one box height, warm-started from `start` when given.
  PostureResult solve(double height, const Eigen::VectorXd* start = nullptr) {
    const auto t0 = std::chrono::steady_clock::now();
    place(height);
    PostureResult r;
    r.height = height;
    Eigen::VectorXd x = start ? *start : nominal_start();
    problem_.reset_evaluations();
    const bool ok = SolveStages<S>{problem_, reduced_, anchored_, full_}.run(x, r.stage);
    r.x = x;
    finish(r);
    // NaN passes no comparison, so it must be named: a NaN cost or residual is no posture.
    r.feasible = ok && std::isfinite(r.cost) && r.residual.value <= settings().tolerance;
    if (!r.feasible) {
      std::ostringstream m;
      m << "height " << height << " m: infeasible: " << r.residual.constraint << " violated by "
        << r.residual.value << " " << r.residual.unit;
      if (r.residual_geometric.value > settings().tolerance &&
          r.residual_geometric.constraint != r.residual.constraint)
        m << ", " << r.residual_geometric.constraint << " off by " << r.residual_geometric.value
          << " " << r.residual_geometric.unit;
      r.message = m.str();
    }
    r.evaluations = problem_.evaluations();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }

  // The feasibility stage alone from x0 (no cost): a feasible posture near x0, if any.
  PostureResult feasible_point(double height, Eigen::VectorXd x0) {
    place(height);
    problem_.reset_evaluations();
    PostureResult r;
    r.height = height;
    r.stage = "feasibility";
    problem_.clamp(x0);
    full_.run(NLOPT_LD_LBFGS, x0, true);
    project(problem_, x0);
    r.x = x0;
    finish(r);
    r.feasible = std::isfinite(r.cost) && r.residual.value <= settings().tolerance;
    if (!r.feasible) r.message = "no feasible point found: " + r.residual.constraint;
    r.evaluations = problem_.evaluations();
    return r;
  }

  // ---- Independent evaluation (also used by the tests) -------------------------------------

  // Every constraint at x for the current height: the worst residual in SI units.
  Residual check(const Eigen::VectorXd& x) {
    const ResidualCheck c = check_residuals(problem_, x);
    worst_geometric_ = c.worst_geometric;
    return c.worst;
  }

  // Decoded quantities at x (after evaluate/check at the same x).
  const AR& robot() const { return problem_.robot(); }
  const AH& human() const { return problem_.human(); }
  W6 wrench(const Eigen::VectorXd& x, int contact) const {
    return x.segment<6>(ixW + 6 * contact) * w_scale;
  }
  Eigen::VectorXd torques_robot() const { return problem_.forces_robot().tail(Robot::n_joints); }
  Eigen::VectorXd torques_human() const { return problem_.forces_human().tail(Human::n_joints); }
  Eigen::Isometry3d box_pose() const { return problem_.placement().X_box; }
  Eigen::Isometry3d handle_pose(int contact) const { return problem_.placement().X_handle[contact]; }
  Eigen::Isometry3d foot_target(int contact) const { return problem_.placement().X_foot[contact]; }
  double cost(const Eigen::VectorXd& x) {
    problem_.evaluate(x.data());
    return problem_.cost();
  }
  // The analytic gradients, exposed for the finite-difference test.
  const Eigen::VectorXd& cost_gradient() const { return problem_.gradient(); }
  const Eigen::MatrixXd& equality_jacobian() const { return problem_.Jeq(); }
  const Eigen::VectorXd& equality_values() const { return problem_.ceq(); }
  void evaluate_at(const Eigen::VectorXd& x) { problem_.evaluate(x.data()); }
  // The reduced problem's cost at the posture x.head(ny), with the wrenches of the static
  // wrench QP, and its gradient (for the finite-difference test); NaN without equilibrium.
  double reduced_cost(const Eigen::VectorXd& x) {
    if (!reduced_.has_equilibrium(x)) return std::numeric_limits<double>::quiet_NaN();
    return reduced_.cost();
  }
  const Eigen::Matrix<double, ny, 1>& reduced_gradient() const { return reduced_.gradient(); }
  // The anchored variables z of a posture (its joints, and the bases of agents without feet),
  // and the reduced cost as a function of them with its gradient (for the finite-difference
  // test); NaN without equilibrium.
  Eigen::VectorXd anchored_variables(const Eigen::VectorXd& x) const {
    return anchored_.variables(x);
  }
  double anchored_cost(const Eigen::VectorXd& z, const Eigen::VectorXd& wrench_seed) {
    reduced_.seed(wrench_seed);
    anchored_.forget();
    anchored_.evaluate(z.data());
    return reduced_.equilibrium() ? reduced_.cost() : std::numeric_limits<double>::quiet_NaN();
  }
  const Eigen::VectorXd& anchored_gradient() const { return anchored_.gradient(); }
  // The posture that z gives (after anchored_cost()).
  const Eigen::Matrix<double, ny, 1>& anchored_posture() const { return anchored_.posture(); }
  void set_height(double h) { place(h); }

 private:
  // A new height: the layout, and no cached evaluation or QP warm start from the last one.
  void place(double height) {
    problem_.place(height);
    reduced_.forget();
  }

  // The result's residuals, cost and torque norms at r.x.
  void finish(PostureResult& r) {
    r.residual = check(r.x);
    r.residual_geometric = worst_geometric_;
    r.cost = problem_.cost() / cost_scale;
    r.torque_norm_robot = problem_.forces_robot().tail(Robot::n_joints).norm();
    r.torque_norm_human = problem_.forces_human().tail(Human::n_joints).norm();
  }

  // Declared in the order they are built: the forms refer to the problem.
  Problem problem_;
  ReducedProblem<S> reduced_{problem_};
  AnchoredProblem<S> anchored_{problem_, reduced_};
  FullProblem<S> full_{problem_};
  Residual worst_geometric_;
};

}  // namespace ergolift::planner
