#pragma once
// The anchored problem: the reduced problem (reduced_problem.hpp) over the joints alone, and
// its SLSQP run. Each agent with a foot keeps that foot (its first) on its floor pose by
// construction: its base pose follows from its joints, X_IB = X_IF* X_BF(s)^-1, so that
// SLSQP runs without the anchor's 6 variables and 6 pose rows per agent (51 variables and 24
// rows instead of 63 and 36 on the paper scenario: its subproblem's Householder sweeps are
// most of a warm posture's time). An agent without feet keeps its base variables.
// The derivatives follow from the implicit function theorem on the anchor's pose rows
// c_a(b, s) = 0: db/ds = -(dc_a/db)^-1 dc_a/ds, with dc_a/db invertible at the anchor (the
// identity in position and in the orientation error's rows).
#include <nlopt.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <vector>

#include "ergolift/planner/reduced_problem.hpp"
#include "ergolift/planner/static_problem.hpp"

namespace ergolift::planner {

template <class S>
class AnchoredProblem {
 public:
  using Problem = StaticProblem<S>;
  using Robot = typename S::Robot;
  using Human = typename S::Human;
  static constexpr int nc = Problem::nc;
  static constexpr int nxR = Problem::nxR, nxH = Problem::nxH, ixH = Problem::ixH;
  static constexpr int ny = Problem::ny, nw = Problem::nw;

  // Finds the anchors and the rows they remove (the pose rows' layout does not depend on the
  // height).
  AnchoredProblem(Problem& problem, ReducedProblem<S>& reduced)
      : problem_(problem), reduced_(reduced) {
    build_anchors();
  }
  AnchoredProblem(const AnchoredProblem&) = delete;
  AnchoredProblem& operator=(const AnchoredProblem&) = delete;

  // The anchored variables z of a posture: its joints, and the bases of agents without feet.
  Eigen::VectorXd variables(const Eigen::VectorXd& x) const {
    Eigen::VectorXd z(z_to_y_.size());
    for (std::size_t k = 0; k < z_to_y_.size(); ++k) z(k) = x(z_to_y_[k]);
    return z;
  }

  // Drops the cached z.
  void forget() { z_cached_ = false; }

  // The posture that z gives, the reduced cost there and its gradient in z, and the
  // remaining pose rows with their Jacobian in z (cached on z).
  void evaluate(const double* zp) {
    const int n_z = static_cast<int>(z_to_y_.size());
    Eigen::Map<const Eigen::VectorXd> z(zp, n_z);
    if (z_cached_ && z == z_cache_) return;
    z_cached_ = true;
    z_cache_ = z;
    for (int k = 0; k < n_z; ++k) y_of_z_(z_to_y_[k]) = z(k);
    if (anchor_[0] >= 0)
      anchored_base<Robot>(problem_.robot(), anchor_[0], y_of_z_.data() + 6, y_of_z_.data());
    if (anchor_[1] >= 0)
      anchored_base<Human>(problem_.human(), anchor_[1], y_of_z_.data() + ixH + 6,
                           y_of_z_.data() + ixH);
    reduced_.evaluate(y_of_z_.data());
    // The pose rows' Jacobian in y (valid whatever the equilibrium: kinematics alone).
    const int n_pose_rows = problem_.n_pose_rows();
    Eigen::MatrixXd J_y = problem_.Jeq().topLeftCorner(n_pose_rows, ny);
    Eigen::VectorXd g_y = reduced_.gradient();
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
      ceq_z_(r) = problem_.ceq()(z_rows_[r]);
      for (int k = 0; k < n_z; ++k) Jeq_z_(r, k) = J_y(z_rows_[r], z_to_y_[k]);
    }
  }

  // The last evaluate(): the reduced cost's gradient in z and the posture y(z).
  const Eigen::VectorXd& gradient() const { return grad_z_; }
  const Eigen::Matrix<double, ny, 1>& posture() const { return y_of_z_; }

  // SLSQP on the anchored problem from x's posture (its anchor feet on their floor poses;
  // its wrenches seed the QP); x gets the answer with its optimal wrenches. False when the QP
  // has no equilibrium at the answer.
  bool run(Eigen::VectorXd& x) {
    reduced_.seed(x.tail(nw));
    forget();
    const int n_z = static_cast<int>(z_to_y_.size());
    const int m = static_cast<int>(z_rows_.size());
    nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, n_z);
    std::vector<double> lb_y, ub_y, lb(n_z), ub(n_z);
    problem_.bounds(lb_y, ub_y);
    for (int k = 0; k < n_z; ++k) {
      lb[k] = lb_y[z_to_y_[k]];
      ub[k] = ub_y[z_to_y_[k]];
    }
    const PlannerSettings& settings = problem_.settings();
    nlopt_set_lower_bounds(opt, lb.data());
    nlopt_set_upper_bounds(opt, ub.data());
    nlopt_set_maxeval(opt, settings.max_evaluations);
    nlopt_set_min_objective(opt, &f_cost, this);
    const std::vector<double> teq(m, settings.nlopt_constraint_tolerance);
    nlopt_add_equality_mconstraint(opt, m, &f_eq, this, teq.data());
    nlopt_set_ftol_rel(opt, 1e-10);
    nlopt_set_xtol_rel(opt, 1e-9);
    const Eigen::VectorXd z0 = variables(x);
    std::vector<double> zv(z0.data(), z0.data() + n_z);
    for (int k = 0; k < n_z; ++k) zv[k] = std::clamp(zv[k], lb[k], ub[k]);
    double f = 0.0;
    nlopt_optimize(opt, zv.data(), &f);
    nlopt_destroy(opt);
    evaluate(zv.data());
    x.head(ny) = y_of_z_;
    x.tail(nw) = reduced_.wrenches();
    return reduced_.equilibrium();
  }

 private:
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
    for (int r = 0; r < problem_.n_pose_rows(); ++r) {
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
    const Eigen::Isometry3d X_IB = problem_.placement().X_foot[anchor] *
                                   rbd::frame_pose<M>(ws, S::contacts[anchor].frame).inverse();
    const Eigen::AngleAxisd theta(Eigen::Matrix3d(X_IB.linear() * agent.R_nominal.transpose()));
    Eigen::Map<Eigen::Vector3d> p_IB(base), theta_IB(base + 3);
    p_IB = X_IB.translation();
    theta_IB = theta.angle() * theta.axis();
  }

  // NLopt's callbacks: the reduced cost and the remaining pose rows, in z.
  static double f_cost(unsigned, const double* z, double* g, void* data) {
    auto* self = static_cast<AnchoredProblem*>(data);
    self->evaluate(z);
    if (g) Eigen::Map<Eigen::VectorXd>(g, self->grad_z_.size()) = self->grad_z_;
    return self->reduced_.cost();
  }
  static void f_eq(unsigned m, double* res, unsigned n, const double* z, double* g, void* data) {
    auto* self = static_cast<AnchoredProblem*>(data);
    self->evaluate(z);  // the pose rows do not depend on the wrenches
    Eigen::Map<Eigen::VectorXd>(res, m) = self->ceq_z_;
    if (g) Eigen::Map<Eigen::Matrix<double, -1, -1, Eigen::RowMajor>>(g, m, n) = self->Jeq_z_;
  }

  Problem& problem_;
  ReducedProblem<S>& reduced_;
  // Per agent its anchor foot contact (-1: none) and that contact's first pose row; the y
  // index of each z variable; the pose rows it keeps.
  std::array<int, 2> anchor_{-1, -1}, anchor_row_{-1, -1};
  std::vector<int> z_to_y_, z_rows_;
  bool z_cached_ = false;
  Eigen::VectorXd z_cache_, grad_z_, ceq_z_;
  Eigen::MatrixXd Jeq_z_;
  Eigen::Matrix<double, ny, 1> y_of_z_ = Eigen::Matrix<double, ny, 1>::Zero();
};

}  // namespace ergolift::planner
