// The proximal steps around the dual solver: LPs written as QPs with a Hessian tiny
// against the data, solved and certified; well-scaled problems untouched; no heap.
#include "qp_test_support.hpp"

#include "ergolift/qp/proximal_qp_solver.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift::qp;
using namespace ergolift::qp::test_support;

// min x0 + 2 x1 + 3 x2 + ½ scale |x|²  s.t.  x0 + x1 + x2 = 1, −1 ≤ x0 − x1 ≤ 1, |x| ≤ 10.
// For scale → 0 the solution is the LP's vertex (6, 5, −10): x2 as low as it goes, then x0.
void set_small_lp(Problem<3, 1, 1>& p, double scale) {
  p.H = scale * Eigen::Matrix3d::Identity();
  p.g << 1.0, 2.0, 3.0;
  p.A_eq << 1.0, 1.0, 1.0;
  p.b_eq << 1.0;
  p.A << 1.0, -1.0, 0.0;
  p.l << -1.0;
  p.u << 1.0;
  p.lx.setConstant(-10.0);
  p.ux.setConstant(10.0);
}

TEST(ProximalQp, AnLpWithATinyHessianIsSolvedAndCertified) {
  for (const double scale : {1e-300, 1e-100, 1e-30, 1e-16}) {
    Problem<3, 1, 1> p;
    set_small_lp(p, scale);
    ProximalQpSolver<3, 1, 1> solver;
    Result<3, 1, 1> result;
    ASSERT_EQ(solver.solve(p, result), QpStatus::optimal) << "H = " << scale << " I";
    EXPECT_LE((result.x - Eigen::Vector3d(6.0, 5.0, -10.0)).cwiseAbs().maxCoeff(), 1e-9)
        << "H = " << scale << " I: x = " << result.x.transpose();
    const double independent =
        compute_kkt_residuals(p, result.x, result.y_eq, result.y, result.y_x).max();
    EXPECT_LE(independent, kCertified) << "H = " << scale << " I";
    EXPECT_LE(result.kkt.max(), kCertified);
    EXPECT_NEAR(result.objective, 6.0 + 10.0 - 30.0, 1e-9);
    EXPECT_LE(solver.proximal_steps(), 10) << "H = " << scale << " I";
  }
}

TEST(ProximalQp, InfeasibleConstraintsStayInfeasible) {
  Problem<3, 1, 1> p;
  set_small_lp(p, 1e-30);
  p.b_eq << 40.0;  // beyond x0 + x1 + x2 ≤ 30
  ProximalQpSolver<3, 1, 1> solver;
  Result<3, 1, 1> result;
  EXPECT_EQ(solver.solve(p, result), QpStatus::infeasible);
  EXPECT_GE(solver.proximal_steps(), 1);
}

TEST(ProximalQp, WellScaledProblemsGetThePlainAnswerBitForBit) {
  Fixture<10, 3, 20> plain;
  auto proximal = std::make_unique<ProximalQpSolver<10, 3, 20>>();
  auto result = std::make_unique<Result<10, 3, 20>>();
  for (unsigned seed = 0; seed < 200; ++seed) {
    RandomQpSequence<10, 3, 20> sequence(seed);
    sequence.get(*plain.problem);
    const QpStatus expected = plain.solver->solve(*plain.problem, *plain.result);
    ASSERT_EQ(proximal->solve(*plain.problem, *result), expected) << "seed " << seed;
    EXPECT_EQ(proximal->proximal_steps(), 0) << "seed " << seed;
    EXPECT_EQ(result->x, plain.result->x) << "seed " << seed;
    EXPECT_EQ(result->iterations, plain.result->iterations) << "seed " << seed;
  }
}

// Random problems at the controller's size made LPs: H scaled by 1e-30, every variable
// boxed so that the LP is bounded. Wherever the box leaves the constraints feasible (the
// well-scaled problem says so), the proximal solve is optimal and certified; the plain
// solve alone is not (none of 2,000 such problems, which took at most 6 steps each).
TEST(ProximalQp, RandomLpsAtThePaperSizeAreCertified) {
  Fixture<kN, kNEq, kNIneq> reference;
  auto proximal = std::make_unique<ProximalQpSolver<kN, kNEq, kNIneq>>();
  auto result = std::make_unique<Result<kN, kNEq, kNIneq>>();
  auto lp = std::make_unique<Problem<kN, kNEq, kNIneq>>();
  int feasible = 0;
  int plain_failures = 0;
  int most_steps = 0;
  for (unsigned seed = 0; seed < 300; ++seed) {
    RandomQpSequence<kN, kNEq, kNIneq> sequence(seed);
    sequence.get(*reference.problem);
    reference.problem->lx = reference.problem->lx.cwiseMax(-10.0);
    reference.problem->ux = reference.problem->ux.cwiseMin(10.0);
    if (reference.solver->solve(*reference.problem, *reference.result) != QpStatus::optimal) {
      continue;
    }
    ++feasible;
    *lp = *reference.problem;
    lp->H *= 1e-30;
    if (reference.solver->solve(*lp, *reference.result) != QpStatus::optimal) ++plain_failures;
    ASSERT_EQ(proximal->solve(*lp, *result), QpStatus::optimal)
        << "seed " << seed << ": " << proximal->proximal_steps() << " steps, rho " << proximal->rho()
        << ", iterations " << result->iterations << ", kkt " << result->kkt.max();
    const KktResiduals independent =
        compute_kkt_residuals(*lp, result->x, result->y_eq, result->y, result->y_x);
    EXPECT_LE(independent.max(), kCertified)
        << "seed " << seed << ": stationarity " << independent.stationarity << ", primal "
        << independent.primal_feasibility << ", dual " << independent.dual_feasibility
        << ", complementarity " << independent.complementarity << ", "
        << proximal->proximal_steps() << " steps";
    most_steps = std::max(most_steps, proximal->proximal_steps());
  }
  std::printf("[ stats    ] %d feasible boxed LPs of %d x %d eq x %d ineq: plain solve failed on "
              "%d, proximal steps at most %d\n",
              feasible, kN, kNEq, kNIneq, plain_failures, most_steps);
  EXPECT_GE(feasible, 200);
  EXPECT_GT(plain_failures, 0);
}

TEST(ProximalQp, ProximalSolvesDoNotAllocate) {
  Problem<3, 1, 1> p;
  set_small_lp(p, 1e-30);
  ProximalQpSolver<3, 1, 1> solver;
  Result<3, 1, 1> result;
  std::uint64_t allocations = 0;
  int steps = 0;
  for (int k = 0; k < 100; ++k) {
    p.g(0) = 1.0 + 1e-3 * k;
    ergolift::test::HeapCounter counter;
    EXPECT_EQ(solver.solve(p, result), QpStatus::optimal);
    allocations += counter.allocations();
    steps += solver.proximal_steps();
  }
  EXPECT_GT(steps, 0);
  EXPECT_EQ(allocations, 0u);
}

TEST(ProximalQp, DynamicSizesGiveTheFixedSizesAnswer) {
  Problem<3, 1, 1> fixed;
  set_small_lp(fixed, 1e-30);
  Problem<D, D, D> dynamic;
  dynamic.resize(3, 1, 1);
  dynamic.H = fixed.H;
  dynamic.g = fixed.g;
  dynamic.A_eq = fixed.A_eq;
  dynamic.b_eq = fixed.b_eq;
  dynamic.A = fixed.A;
  dynamic.l = fixed.l;
  dynamic.u = fixed.u;
  dynamic.lx = fixed.lx;
  dynamic.ux = fixed.ux;
  ProximalQpSolver<3, 1, 1> fixed_solver;
  Result<3, 1, 1> fixed_result;
  ProximalQpSolver<D, D, D> dynamic_solver(3, 1, 1);
  Result<D, D, D> dynamic_result;
  dynamic_result.resize(3, 1, 1);
  ASSERT_EQ(fixed_solver.solve(fixed, fixed_result), QpStatus::optimal);
  ASSERT_EQ(dynamic_solver.solve(dynamic, dynamic_result), QpStatus::optimal);
  EXPECT_EQ(fixed_solver.proximal_steps(), dynamic_solver.proximal_steps());
  EXPECT_LE((fixed_result.x - dynamic_result.x).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
