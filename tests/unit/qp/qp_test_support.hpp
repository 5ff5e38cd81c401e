#pragma once
// Shared helpers of the QP solver tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <random>

#include "ergolift/qp/dense_qp_solver.hpp"
#include "ergolift/test/random_qp.hpp"
#include "paper_qp_sizes.hpp"

namespace ergolift::qp::test_support {

using ergolift::test::RandomQpOptions;
using ergolift::test::RandomQpSequence;

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kCertified = 1e-8;

template <int N, int NEq, int NIneq>
struct Fixture {
  std::unique_ptr<DenseQpSolver<N, NEq, NIneq>> solver = std::make_unique<DenseQpSolver<N, NEq, NIneq>>();
  std::unique_ptr<Problem<N, NEq, NIneq>> problem = std::make_unique<Problem<N, NEq, NIneq>>();
  std::unique_ptr<Result<N, NEq, NIneq>> result = std::make_unique<Result<N, NEq, NIneq>>();
};

inline constexpr int D = Eigen::Dynamic;
using DynamicProblem = Problem<D, D, D>;
// Hand-written small cases share the dynamic-size instantiation (the same algorithm).
struct DynamicFixture {
  DynamicFixture(int n, int n_eq, int n_ineq)
      : solver(std::make_unique<DenseQpSolver<D, D, D>>(n, n_eq, n_ineq)),
        problem(std::make_unique<DynamicProblem>()),
        result(std::make_unique<Result<D, D, D>>()) {
    problem->resize(n, n_eq, n_ineq);
    result->resize(n, n_eq, n_ineq);
  }
  std::unique_ptr<DenseQpSolver<D, D, D>> solver;
  std::unique_ptr<DynamicProblem> problem;
  std::unique_ptr<Result<D, D, D>> result;
};

template <int N, int NEq, int NIneq>
void check_random_problems(int count, unsigned first_seed, RandomQpOptions options = {}) {
  Fixture<N, NEq, NIneq> f;
  double worst = 0.0;
  long iterations = 0;
  int max_iterations = 0;
  long active = 0;
  for (int k = 0; k < count; ++k) {
    const unsigned seed = first_seed + static_cast<unsigned>(k);
    RandomQpSequence<N, NEq, NIneq> sequence(seed, N, NEq, NIneq, options);
    sequence.get(*f.problem);
    const QpStatus status = f.solver->solve(*f.problem, *f.result);
    ASSERT_EQ(status, QpStatus::optimal) << "seed " << seed;
    ASSERT_LE(f.result->kkt.max(), kCertified) << "seed " << seed;
    // The solver certifies from its own products; recompute the residuals independently.
    const double independent = ergolift::qp::compute_kkt_residuals(
        *f.problem, f.result->x, f.result->y_eq, f.result->y, f.result->y_x).max();
    ASSERT_LE(independent, kCertified) << "seed " << seed;
    worst = std::max({worst, f.result->kkt.max(), independent});
    iterations += f.result->iterations;
    max_iterations = std::max(max_iterations, f.result->iterations);
    active += f.result->active_set.size();
  }
  std::printf("[ stats    ] N=%d NEq=%d NIneq=%d: %d problems, worst scaled KKT residual %.2e, "
              "iterations mean %.1f max %d, active mean %.1f\n",
              N, NEq, NIneq, count, worst, static_cast<double>(iterations) / count, max_iterations,
              static_cast<double>(active) / count);
}

}  // namespace ergolift::qp::test_support
