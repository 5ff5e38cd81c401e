#pragma once
// Random feasible QP instances and slowly changing sequences of them, for the QP tests and
// the QP benchmark. Each instance is feasible by construction: a reference point x0
// satisfies every constraint, with a random slack (zero for some rows, so that weakly
// active constraints are common).

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Core>

#include "ergolift/qp/problem.hpp"

namespace ergolift::test {

struct RandomQpOptions {
  double tight_fraction = 0.1;     // rows whose slack at x0 is zero
  double two_sided_fraction = 0.3;  // rows with both l and u finite
  double bounded_variable_fraction = 0.5;
  double gradient_scale = 10.0;    // larger pushes the optimum onto more constraints
  double hessian_regularisation = 1e-2;
  double equal_bounds_fraction = 0.0;  // rows and variables with l = u (at x0)
};

// Holds the factors of one instance so that it can be perturbed smoothly (a control loop).
template <int N, int NEq, int NIneq>
class RandomQpSequence {
 public:
  using ProblemType = qp::Problem<N, NEq, NIneq>;

  RandomQpSequence(unsigned seed, int n = N, int n_eq = NEq, int n_ineq = NIneq,
                   RandomQpOptions options = {})
      : rng_(seed), options_(options) {
    W_.resize(n + 4, n);
    x0_.resize(n);
    g_.resize(n);
    A_eq_.resize(n_eq, n);
    A_.resize(n_ineq, n);
    slack_lower_.resize(n_ineq);
    slack_upper_.resize(n_ineq);
    slack_lx_.resize(n);
    slack_ux_.resize(n);
    fill(W_);
    fill(x0_);
    fill(g_);
    g_ *= options_.gradient_scale;
    fill(A_eq_);
    fill(A_);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double inf = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n_ineq; ++i) {
      const double slack = unit(rng_) < options_.tight_fraction ? 0.0 : unit(rng_);
      const double other = 0.5 + unit(rng_);
      const double kind = unit(rng_);
      if (unit(rng_) < options_.equal_bounds_fraction) {
        slack_lower_(i) = 0.0;
        slack_upper_(i) = 0.0;
      } else if (kind < options_.two_sided_fraction) {
        slack_lower_(i) = slack;
        slack_upper_(i) = other;
      } else if (kind < 0.5 * (1.0 + options_.two_sided_fraction)) {
        slack_lower_(i) = slack;
        slack_upper_(i) = inf;
      } else {
        slack_lower_(i) = inf;
        slack_upper_(i) = slack;
      }
    }
    for (int k = 0; k < n; ++k) {
      const bool bounded = unit(rng_) < options_.bounded_variable_fraction;
      slack_lx_(k) = bounded ? 0.5 + unit(rng_) : inf;
      slack_ux_(k) = bounded ? 0.5 + unit(rng_) : inf;
      if (unit(rng_) < options_.equal_bounds_fraction) {
        slack_lx_(k) = 0.0;
        slack_ux_(k) = 0.0;
      }
    }
  }

  // Writes the current instance.
  void get(ProblemType& p) const {
    p.H.noalias() = W_.transpose() * W_;
    p.H.diagonal().array() += options_.hessian_regularisation;
    p.g = g_;
    p.A_eq = A_eq_;
    p.b_eq.noalias() = A_eq_ * x0_;
    p.A = A_;
    for (Eigen::Index i = 0; i < A_.rows(); ++i) {
      const double v = A_.row(i).dot(x0_);
      p.l(i) = v - slack_lower_(i);
      p.u(i) = v + slack_upper_(i);
    }
    p.lx = x0_ - slack_lx_;
    p.ux = x0_ + slack_ux_;
  }

  // Changes every matrix and vector by about `rate` (relative), as one control tick would.
  void advance(double rate) {
    perturb(W_, rate);
    perturb(A_eq_, rate);
    perturb(A_, rate);
    perturb(g_, rate * options_.gradient_scale);
    perturb(x0_, rate);
  }

 private:
  template <typename M>
  void fill(M& m) {
    std::normal_distribution<double> normal(0.0, 1.0);
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      for (Eigen::Index i = 0; i < m.rows(); ++i) m(i, j) = normal(rng_);
    }
  }
  template <typename M>
  void perturb(M& m, double rate) {
    std::normal_distribution<double> normal(0.0, rate);
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      for (Eigen::Index i = 0; i < m.rows(); ++i) m(i, j) += normal(rng_);
    }
  }

  std::mt19937_64 rng_;
  RandomQpOptions options_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic> W_;
  Eigen::Matrix<double, Eigen::Dynamic, 1> x0_;
  Eigen::Matrix<double, Eigen::Dynamic, 1> g_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic> A_eq_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic> A_;
  Eigen::Matrix<double, Eigen::Dynamic, 1> slack_lower_;
  Eigen::Matrix<double, Eigen::Dynamic, 1> slack_upper_;
  Eigen::Matrix<double, Eigen::Dynamic, 1> slack_lx_;
  Eigen::Matrix<double, Eigen::Dynamic, 1> slack_ux_;
};

}  // namespace ergolift::test
