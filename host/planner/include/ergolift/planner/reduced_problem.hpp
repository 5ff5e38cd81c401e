#pragma once
// The reduced problem: the coupled static problem (static_problem.hpp) over the postures
// alone. Its variables are the postures y = x.head(ny); its equalities the poses of feet and
// hands; its cost the optimal value of the static wrench QP at y (static_wrench_qp.hpp), which
// carries the equilibrium, the cones and the effort limits. By the envelope theorem its
// gradient is the Lagrangian's, with the QP's multipliers. SLSQP runs on it with the anchor
// feet eliminated (anchored_problem.hpp): 51 variables and no inequality rows instead of 111
// and 254 (the paper scenario).
#include <Eigen/Core>
#include <vector>

#include "ergolift/planner/static_problem.hpp"
#include "ergolift/planner/static_wrench_qp.hpp"

namespace ergolift::planner {

template <class S>
class ReducedProblem {
 public:
  using Problem = StaticProblem<S>;
  static constexpr int nc = Problem::nc;
  static constexpr int nx = Problem::nx, ny = Problem::ny, nw = Problem::nw;
  static constexpr int ixW = Problem::ixW;
  static constexpr int kEquilibriumRows = Problem::kEquilibriumRows;
  // A posture where no wrench holds the agents (the QP infeasible) gets a cost far above any
  // optimum and no slope, so that SLSQP's line search steps back from it.
  static constexpr double kNoEquilibriumCost = 1e12;

  explicit ReducedProblem(Problem& problem) : problem_(problem) {
    std::vector<int> fixed;
    for (int i = 0; i < nc; ++i)
      if (problem_.point_hold(i))
        for (int k = 3; k < 6; ++k) fixed.push_back(6 * i + k);
    wrench_qp_.resize(nw, kEquilibriumRows, fixed, Problem::n_inequalities);
  }
  ReducedProblem(const ReducedProblem&) = delete;
  ReducedProblem& operator=(const ReducedProblem&) = delete;

  // Drops the cached posture and the QP's warm start (a new height).
  void forget() {
    reduced_cached_ = false;
    wrench_qp_.forget_warm_start();
  }

  // The next evaluation starts the QP cold from these (scaled) wrenches.
  void seed(const Eigen::VectorXd& w) {
    w_reduced_ = w;
    forget();
  }

  // The cost and its gradient at the posture y (cached on y). The QP's data need only the
  // wrench columns (an evaluation without posture derivatives); the gradient needs the
  // posture columns at the QP's wrenches (a second evaluation with them).
  void evaluate(const double* yp) {
    Eigen::Map<const Eigen::Matrix<double, ny, 1>> y(yp);
    if (reduced_cached_ && y == y_cache_) return;
    reduced_cached_ = true;
    y_cache_ = y;
    Eigen::VectorXd x(nx);
    x << y, w_reduced_;
    problem_.evaluate(x.data(), false);
    const int n_pose_rows = problem_.n_pose_rows();
    wrench_hessian(H_w_);
    const qp::QpStatus status = wrench_qp_.solve(
        H_w_, problem_.gradient().tail(nw),
        problem_.Jeq().block(n_pose_rows, ixW, kEquilibriumRows, nw),
        problem_.ceq().segment(n_pose_rows, kEquilibriumRows), problem_.Jin().rightCols(nw),
        problem_.cin(), w_reduced_);
    reduced_equilibrium_ = status == qp::QpStatus::optimal;
    if (!reduced_equilibrium_) {
      cost_reduced_ = kNoEquilibriumCost;
      grad_reduced_.setZero();
      return;
    }
    w_reduced_ = wrench_qp_.w();
    x.tail(nw) = w_reduced_;
    problem_.evaluate(x.data());
    cost_reduced_ = problem_.cost() + wrench_qp_.regularization_value();
    grad_reduced_ = problem_.gradient().head(ny) +
                    problem_.Jeq().block(n_pose_rows, 0, kEquilibriumRows, ny).transpose() *
                        wrench_qp_.y_eq() +
                    problem_.Jin().leftCols(ny).transpose() * wrench_qp_.y_in();
  }

  // Whether the QP finds an equilibrium at x's posture, started cold from x's wrenches (and
  // evaluates there).
  bool has_equilibrium(const Eigen::VectorXd& x) {
    seed(x.tail(nw));
    evaluate(x.data());
    return reduced_equilibrium_;
  }

  // The last evaluate(): whether the QP found an equilibrium, the cost (kNoEquilibriumCost
  // without one), its gradient in y, and the QP's wrenches.
  bool equilibrium() const { return reduced_equilibrium_; }
  double cost() const { return cost_reduced_; }
  const Eigen::Matrix<double, ny, 1>& gradient() const { return grad_reduced_; }
  const Eigen::VectorXd& wrenches() const { return w_reduced_; }

 private:
  // The Hessian of the cost in the (scaled) wrench variables at the current posture: the
  // torques are tau_a = g_a - sum_i J_i,jointsᵀ w_i w_scale for the contacts i of agent a.
  void wrench_hessian(Eigen::Matrix<double, nw, nw>& H) const {
    constexpr double cost_scale = Problem::cost_scale, w_scale = Problem::w_scale;
    H.setZero();
    auto agent_block = [&](const auto& agent, control::Agent who, double weight) {
      using A = std::decay_t<decltype(agent)>;
      for (int i = 0; i < nc; ++i) {
        if (S::contacts[i].agent != who) continue;
        const auto Ji = agent.J_contact[problem_.agent_index(i)].template rightCols<A::n>();
        for (int k = 0; k < nc; ++k) {
          if (S::contacts[k].agent != who) continue;
          const auto Jk = agent.J_contact[problem_.agent_index(k)].template rightCols<A::n>();
          H.template block<6, 6>(6 * i, 6 * k).noalias() =
              (cost_scale * weight * w_scale * w_scale) * Ji * Jk.transpose();
        }
      }
    };
    agent_block(problem_.robot(), control::Agent::robot, problem_.settings().torque_weight_robot);
    agent_block(problem_.human(), control::Agent::human, problem_.settings().torque_weight_human);
  }

  Problem& problem_;
  StaticWrenchQp wrench_qp_;
  bool reduced_cached_ = false, reduced_equilibrium_ = false;
  Eigen::Matrix<double, ny, 1> y_cache_, grad_reduced_;
  Eigen::VectorXd w_reduced_;
  Eigen::Matrix<double, nw, nw> H_w_;
  double cost_reduced_ = 0.0;
};

}  // namespace ergolift::planner
