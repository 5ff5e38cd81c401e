// Known answers, degenerate, infeasible and invalid problems, iteration cap, results.
#include "qp_test_support.hpp"

#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift::qp;
using namespace ergolift::qp::test_support;

TEST(QpSolver, DynamicSizeMatchesFixedSize) {
  Fixture<10, 3, 20> f;
  DenseQpSolver<D, D, D> dynamic_solver(10, 3, 20);
  Problem<D, D, D> dynamic_problem;
  dynamic_problem.resize(10, 3, 20);
  Result<D, D, D> dynamic_result;
  dynamic_result.resize(10, 3, 20);
  for (unsigned seed = 0; seed < 100; ++seed) {
    RandomQpSequence<10, 3, 20> sequence(seed);
    sequence.get(*f.problem);
    dynamic_problem.H = f.problem->H;
    dynamic_problem.g = f.problem->g;
    dynamic_problem.A_eq = f.problem->A_eq;
    dynamic_problem.b_eq = f.problem->b_eq;
    dynamic_problem.A = f.problem->A;
    dynamic_problem.l = f.problem->l;
    dynamic_problem.u = f.problem->u;
    dynamic_problem.lx = f.problem->lx;
    dynamic_problem.ux = f.problem->ux;
    ASSERT_EQ(f.solver->solve(*f.problem, *f.result), QpStatus::optimal);
    ASSERT_EQ(dynamic_solver.solve(dynamic_problem, dynamic_result), QpStatus::optimal);
    EXPECT_EQ(f.result->iterations, dynamic_result.iterations);
    EXPECT_LE((f.result->x - dynamic_result.x).norm(), 1e-12 * (1.0 + f.result->x.norm()));
  }
}

TEST(QpSolver, SizeMismatchIsInvalidInput) {
  DenseQpSolver<D, D, D> solver(4, 1, 3);
  Problem<D, D, D> problem;
  problem.resize(5, 1, 3);
  problem.H.setIdentity();
  problem.g.setZero();
  problem.A_eq.setOnes();
  problem.b_eq.setZero();
  problem.A.setOnes();
  problem.l.setConstant(-1.0);
  problem.u.setConstant(1.0);
  problem.lx.setConstant(-kInf);
  problem.ux.setConstant(kInf);
  Result<D, D, D> result;
  result.resize(5, 1, 3);
  EXPECT_EQ(solver.solve(problem, result), QpStatus::invalid_input);
}

// ---- known answers

TEST(QpSolver, KnownAnswerWithBothSides) {
  // min ½‖x − (2, −3)‖²  s.t. x0 + x1 = 0, −1 ≤ x0 − x1 ≤ 1, x ≥ −0.2
  DynamicFixture f(2, 1, 1);
  DynamicProblem& p = *f.problem;
  p.H.setIdentity();
  p.g << -2.0, 3.0;
  p.A_eq << 1.0, 1.0;
  p.b_eq << 0.0;
  p.A << 1.0, -1.0;
  p.l << -1.0;
  p.u << 1.0;
  p.lx << -0.2, -0.2;
  p.ux << kInf, kInf;
  ASSERT_EQ(f.solver->solve(p, *f.result), QpStatus::optimal);
  // On x0 + x1 = 0 the unconstrained optimum is (2.5, −2.5); x0 − x1 ≤ 1 gives (0.5, −0.5),
  // and x1 ≥ −0.2 then gives (0.2, −0.2).
  EXPECT_NEAR(f.result->x(0), 0.2, 1e-12);
  EXPECT_NEAR(f.result->x(1), -0.2, 1e-12);
  EXPECT_EQ(f.result->active_set.bounds(1), ergolift::qp::active_side::lower);
  EXPECT_LT(f.result->y_x(1), 0.0);
  EXPECT_LE(f.result->kkt.max(), kCertified);
  EXPECT_NEAR(f.result->objective, p.objective(f.result->x), 1e-12);
}

// ---- degenerate cases

TEST(QpDegenerate, RedundantAndDependentEqualities) {
  Fixture<10, 5, 20> f;
  for (unsigned seed = 0; seed < 200; ++seed) {
    RandomQpSequence<10, 5, 20> sequence(seed);
    sequence.get(*f.problem);
    Problem<10, 5, 20>& p = *f.problem;
    p.A_eq.row(3) = p.A_eq.row(0);  // duplicate
    p.b_eq(3) = p.b_eq(0);
    p.A_eq.row(4) = 2.0 * p.A_eq.row(1) - 0.5 * p.A_eq.row(2);  // linear combination
    p.b_eq(4) = 2.0 * p.b_eq(1) - 0.5 * p.b_eq(2);
    ASSERT_EQ(f.solver->solve(p, *f.result), QpStatus::optimal) << "seed " << seed;
    ASSERT_LE(f.result->kkt.max(), kCertified) << "seed " << seed;
  }
}

TEST(QpDegenerate, InconsistentDependentEqualitiesAreInfeasible) {
  Fixture<10, 5, 20> f;
  for (unsigned seed = 0; seed < 50; ++seed) {
    RandomQpSequence<10, 5, 20> sequence(seed);
    sequence.get(*f.problem);
    Problem<10, 5, 20>& p = *f.problem;
    p.A_eq.row(4) = p.A_eq.row(0) + p.A_eq.row(1);
    p.b_eq(4) = p.b_eq(0) + p.b_eq(1) + 0.1;
    EXPECT_EQ(f.solver->solve(p, *f.result), QpStatus::infeasible) << "seed " << seed;
  }
}

TEST(QpDegenerate, EqualLowerAndUpperBounds) {
  RandomQpOptions options;
  options.equal_bounds_fraction = 0.05;  // about 7 rows and 2 variables pinned
  check_random_problems<kN, kNEq, kNIneq>(300, 10000, options);
  options.equal_bounds_fraction = 0.3;
  check_random_problems<10, 3, 20>(500, 11000, options);
}

// Constructs a problem whose optimum x* is known, with `tight` rows passing through x*:
// `strong` of them with positive multipliers, the others weakly active (zero multiplier).
// With more tight rows than free dimensions the active set is rank deficient at x*.
template <int N, int NEq, int NIneq>
void make_degenerate_vertex(unsigned seed, int tight, int strong, Problem<N, NEq, NIneq>& p,
                            Eigen::Matrix<double, N, 1>& x_star) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto random = [&](auto& m) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) m(i, j) = normal(rng);
  };
  Eigen::Matrix<double, N, N> W;
  random(W);
  p.H = W.transpose() * W + 0.1 * Eigen::Matrix<double, N, N>::Identity();
  random(x_star);
  random(p.A_eq);
  p.b_eq = p.A_eq * x_star;
  random(p.A);
  // Tight rows: the first `tight` rows are combinations of a few base rows, so that many of
  // them are linearly dependent too.
  for (int i = 2 * (N - NEq); i < tight; ++i) {
    p.A.row(i) = normal(rng) * p.A.row(i % (N - NEq)) + normal(rng) * p.A.row((i + 1) % (N - NEq));
  }
  Eigen::Matrix<double, NIneq, 1> y = Eigen::Matrix<double, NIneq, 1>::Zero();
  for (int i = 0; i < NIneq; ++i) {
    const double v = p.A.row(i).dot(x_star);
    if (i < tight) {
      p.l(i) = v;
      p.u(i) = (i % 3 == 0) ? v + 1.0 : kInf;
      if (i < strong) y(i) = -(0.1 + unit(rng));  // lower side active
    } else {
      p.l(i) = v - 0.5 - unit(rng);
      p.u(i) = v + 0.5 + unit(rng);
    }
  }
  Eigen::Matrix<double, NEq, 1> y_eq;
  random(y_eq);
  p.g = -(p.H * x_star + p.A_eq.transpose() * y_eq + p.A.transpose() * y);
  p.lx.setConstant(-kInf);
  p.ux.setConstant(kInf);
}

TEST(QpDegenerate, RankDeficientActiveSetsAndWeaklyActiveConstraints) {
  Fixture<kN, kNEq, kNIneq> f;
  Eigen::Matrix<double, kN, 1> x_star;
  for (unsigned seed = 0; seed < 300; ++seed) {
    const int tight = kNFree + 4 + static_cast<int>(seed % 60);  // more than the free dimensions
    const int strong = static_cast<int>(seed % 12);
    make_degenerate_vertex(seed, tight, strong, *f.problem, x_star);
    ASSERT_EQ(f.solver->solve(*f.problem, *f.result), QpStatus::optimal) << "seed " << seed;
    ASSERT_LE(f.result->kkt.max(), kCertified) << "seed " << seed;
    // Strictly convex: the optimum is unique.
    EXPECT_LE((f.result->x - x_star).norm(), 1e-6 * (1.0 + x_star.norm())) << "seed " << seed;
  }
}

TEST(QpDegenerate, AllConstraintsWeaklyActiveAtUnconstrainedOptimum) {
  Fixture<8, 0, 30> f;
  Eigen::Matrix<double, 8, 1> x_star;
  for (unsigned seed = 0; seed < 200; ++seed) {
    make_degenerate_vertex(seed, 30, 0, *f.problem, x_star);
    ASSERT_EQ(f.solver->solve(*f.problem, *f.result), QpStatus::optimal) << "seed " << seed;
    ASSERT_LE(f.result->kkt.max(), kCertified);
    EXPECT_LE((f.result->x - x_star).norm(), 1e-8 * (1.0 + x_star.norm()));
  }
}

// ---- infeasible problems

TEST(QpInfeasible, ConflictingRows) {
  Fixture<kN, kNEq, kNIneq> f;
  for (unsigned seed = 0; seed < 100; ++seed) {
    RandomQpSequence<kN, kNEq, kNIneq> sequence(seed);
    sequence.get(*f.problem);
    Problem<kN, kNEq, kNIneq>& p = *f.problem;
    // Row 1 copies row 0 and asks for a value above row 0's upper bound.
    p.A.row(1) = 2.0 * p.A.row(0);
    p.u(0) = 1.0;
    p.l(0) = -kInf;
    p.l(1) = 2.0 * 1.0 + 0.01;
    p.u(1) = kInf;
    const QpStatus status = f.solver->solve(p, *f.result);
    EXPECT_EQ(status, QpStatus::infeasible) << "seed " << seed;
    EXPECT_LT(f.result->iterations, f.solver->settings().max_iterations);
  }
}

TEST(QpInfeasible, BoundsIncompatibleWithEqualities) {
  DynamicFixture f(3, 1, 1);
  DynamicProblem& p = *f.problem;
  p.H.setIdentity();
  p.g.setZero();
  p.A_eq << 1.0, 1.0, 1.0;
  p.b_eq << 10.0;
  p.A << 1.0, 0.0, 0.0;
  p.l << -kInf;
  p.u << kInf;
  p.lx.setZero();
  p.ux.setOnes();
  EXPECT_EQ(f.solver->solve(p, *f.result), QpStatus::infeasible);
  EXPECT_LE(f.result->iterations, 6);
}

TEST(QpInfeasible, RandomInfeasibleDetectedBeforeTheCap) {
  // Random rows plus a box that excludes every feasible point of a random subset.
  Fixture<10, 3, 20> f;
  int detected = 0;
  for (unsigned seed = 0; seed < 200; ++seed) {
    RandomQpSequence<10, 3, 20> sequence(seed);
    sequence.get(*f.problem);
    Problem<10, 3, 20>& p = *f.problem;
    // a·x ≥ 1 and −a·x ≥ 0 (i.e. a·x ≤ 0) through two rows with opposite normals.
    p.A.row(5) = -p.A.row(4);
    p.l(4) = 1.0;
    p.u(4) = kInf;
    p.l(5) = 0.0;
    p.u(5) = kInf;
    const QpStatus status = f.solver->solve(p, *f.result);
    EXPECT_EQ(status, QpStatus::infeasible) << "seed " << seed;
    EXPECT_LT(f.result->iterations, 60) << "seed " << seed;
    detected += status == QpStatus::infeasible;
  }
  EXPECT_EQ(detected, 200);
}

// ---- invalid input

TEST(QpInvalidInput, NanInfAndInconsistentBoundsAreRejected) {
  Fixture<10, 3, 20> f;
  RandomQpSequence<10, 3, 20> sequence(42);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using P = Problem<10, 3, 20>;
  const std::function<void(P&)> corruptions[] = {
      [&](P& p) { p.H(2, 3) = nan; },
      [&](P& p) { p.H(1, 1) = kInf; },
      [&](P& p) { p.g(0) = nan; },
      [&](P& p) { p.g(4) = -kInf; },
      [&](P& p) { p.A_eq(1, 2) = nan; },
      [&](P& p) { p.b_eq(0) = kInf; },
      [&](P& p) { p.A(7, 3) = nan; },
      [&](P& p) { p.A(0, 0) = kInf; },
      [&](P& p) { p.l(3) = nan; },
      [&](P& p) { p.u(3) = nan; },
      [&](P& p) { p.lx(1) = nan; },
      [&](P& p) { p.l(2) = 1.0; p.u(2) = 0.0; },      // l > u
      [&](P& p) { p.lx(2) = 1.0; p.ux(2) = 0.5; },    // lx > ux
      [&](P& p) { p.l(5) = kInf; },                  // lower bound +∞
      [&](P& p) { p.ux(5) = -kInf; },                // upper bound −∞
      [&](P& p) { p.H(0, 1) += 1e-3; },              // not symmetric
      [&](P& p) { p.H = -p.H; },                     // negative definite
      [&](P& p) { p.H.setZero(); },                  // singular
  };
  int index = 0;
  for (const auto& corrupt : corruptions) {
    sequence.get(*f.problem);
    corrupt(*f.problem);
    EXPECT_EQ(f.solver->solve(*f.problem, *f.result), QpStatus::invalid_input) << "case " << index;
    EXPECT_EQ(f.result->status, QpStatus::invalid_input);
    ++index;
  }
  // The solver is still usable afterwards.
  sequence.get(*f.problem);
  EXPECT_EQ(f.solver->solve(*f.problem, *f.result), QpStatus::optimal);
}

TEST(QpInvalidInput, StatusValuesAreStable) {
  EXPECT_EQ(static_cast<int>(QpStatus::optimal), 0);
  EXPECT_EQ(static_cast<int>(QpStatus::infeasible), 1);
  EXPECT_EQ(static_cast<int>(QpStatus::iteration_limit), 2);
  EXPECT_EQ(static_cast<int>(QpStatus::numerical_failure), 3);
  EXPECT_EQ(static_cast<int>(QpStatus::invalid_input), 4);
  EXPECT_STREQ(ergolift::qp::to_string(QpStatus::iteration_limit), "iteration_limit");
}

TEST(QpSolver, IterationLimitIsReported) {
  Fixture<kN, kNEq, kNIneq> f;
  RandomQpSequence<kN, kNEq, kNIneq> sequence(3);
  sequence.get(*f.problem);
  f.solver->settings().max_iterations = 3;
  EXPECT_EQ(f.solver->solve(*f.problem, *f.result), QpStatus::iteration_limit);
  EXPECT_EQ(f.result->iterations, 3);
  f.solver->settings().max_iterations = 200;
  EXPECT_EQ(f.solver->solve(*f.problem, *f.result), QpStatus::optimal);
}

TEST(QpSolver, KktResidualsExposeAWrongAnswer) {
  Fixture<kN, kNEq, kNIneq> f;
  RandomQpSequence<kN, kNEq, kNIneq> sequence(5);
  sequence.get(*f.problem);
  ASSERT_EQ(f.solver->solve(*f.problem, *f.result), QpStatus::optimal);
  Eigen::Matrix<double, kN, 1> x = f.result->x;
  x(3) += 1e-4;
  const auto moved = ergolift::qp::compute_kkt_residuals(*f.problem, x, f.result->y_eq,
                                                         f.result->y, f.result->y_x);
  EXPECT_GT(moved.max(), 1e-6);
  Eigen::Matrix<double, kNIneq, 1> y = f.result->y;
  for (int i = 0; i < kNIneq; ++i) y(i) = -y(i);  // wrong signs
  const auto flipped = ergolift::qp::compute_kkt_residuals(*f.problem, f.result->x,
                                                           f.result->y_eq, y, f.result->y_x);
  EXPECT_GT(flipped.max(), 1e-6);
}

TEST(QpSolver, ActiveSetAndMultipliersAreConsistent) {
  Fixture<kN, kNEq, kNIneq> f;
  for (unsigned seed = 0; seed < 100; ++seed) {
    RandomQpSequence<kN, kNEq, kNIneq> sequence(seed);
    sequence.get(*f.problem);
    ASSERT_EQ(f.solver->solve(*f.problem, *f.result), QpStatus::optimal);
    const auto& p = *f.problem;
    const auto& r = *f.result;
    for (int i = 0; i < kNIneq; ++i) {
      const double v = p.A.row(i).dot(r.x);
      const double scale = 1e-9 * (1.0 + std::abs(v));
      switch (r.active_set.rows(i)) {
        case ergolift::qp::active_side::lower:
          EXPECT_NEAR(v, p.l(i), scale);
          EXPECT_LE(r.y(i), 0.0);
          break;
        case ergolift::qp::active_side::upper:
          EXPECT_NEAR(v, p.u(i), scale);
          EXPECT_GE(r.y(i), 0.0);
          break;
        default:
          EXPECT_EQ(r.y(i), 0.0);
      }
    }
    EXPECT_LE(r.active_set.size(), kNFree);  // at most kNFree independent sides
  }
}

}  // namespace
