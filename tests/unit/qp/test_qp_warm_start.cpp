// Warm-started sequences and the absence of heap allocations in a solve.
#include "qp_test_support.hpp"

#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift::qp;
using namespace ergolift::qp::test_support;

// ---- warm start

TEST(QpWarmStart, SequencesAgreeWithColdSolves) {
  Fixture<kN, kNEq, kNIneq> warm;
  Fixture<kN, kNEq, kNIneq> cold;
  long warm_iterations = 0;
  long cold_iterations = 0;
  double worst_difference = 0.0;
  double worst_residual = 0.0;
  int ticks = 0;
  for (unsigned seed = 0; seed < 20; ++seed) {
    RandomQpSequence<kN, kNEq, kNIneq> sequence(100 + seed);
    sequence.get(*warm.problem);
    ASSERT_EQ(warm.solver->solve(*warm.problem, *warm.result), QpStatus::optimal);
    for (int tick = 0; tick < 100; ++tick) {
      sequence.advance(0.01);  // H, A, A_eq, g and the bounds all change by about 1 %
      sequence.get(*warm.problem);
      const QpStatus warm_status =
          warm.solver->solve(*warm.problem, warm.result->active_set, *warm.result);
      const QpStatus cold_status = cold.solver->solve(*warm.problem, *cold.result);
      ASSERT_EQ(warm_status, QpStatus::optimal) << "seed " << seed << " tick " << tick;
      ASSERT_EQ(cold_status, QpStatus::optimal) << "seed " << seed << " tick " << tick;
      ASSERT_LE(warm.result->kkt.max(), kCertified);
      const double difference =
          (warm.result->x - cold.result->x).norm() / (1.0 + cold.result->x.norm());
      ASSERT_LE(difference, 1e-7) << "seed " << seed << " tick " << tick;
      EXPECT_NEAR(warm.result->objective, cold.result->objective,
                  1e-9 * (1.0 + std::abs(cold.result->objective)));
      worst_difference = std::max(worst_difference, difference);
      worst_residual = std::max(worst_residual, warm.result->kkt.max());
      warm_iterations += warm.result->iterations;
      cold_iterations += cold.result->iterations;
      ++ticks;
    }
  }
  std::printf("[ stats    ] %d warm-started ticks: iterations mean %.2f (cold %.2f), worst "
              "relative difference to cold %.2e, worst scaled KKT residual %.2e\n",
              ticks, static_cast<double>(warm_iterations) / ticks,
              static_cast<double>(cold_iterations) / ticks, worst_difference, worst_residual);
  EXPECT_LT(warm_iterations * 4, cold_iterations);
}

TEST(QpWarmStart, ArbitraryInitialActiveSetsAreSafe) {
  Fixture<kN, kNEq, kNIneq> f;
  Fixture<kN, kNEq, kNIneq> cold;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> side(-1, 1);
  for (unsigned seed = 0; seed < 200; ++seed) {
    RandomQpSequence<kN, kNEq, kNIneq> sequence(seed);
    sequence.get(*f.problem);
    ergolift::qp::ActiveSet<kN, kNIneq> initial;
    for (int i = 0; i < kNIneq; ++i) initial.rows(i) = static_cast<std::int8_t>(side(rng));
    for (int k = 0; k < kN; ++k) initial.bounds(k) = static_cast<std::int8_t>(side(rng));
    ASSERT_EQ(f.solver->solve(*f.problem, initial, *f.result), QpStatus::optimal);
    ASSERT_LE(f.result->kkt.max(), kCertified);
    ASSERT_EQ(cold.solver->solve(*f.problem, *cold.result), QpStatus::optimal);
    EXPECT_LE((f.result->x - cold.result->x).norm(), 1e-7 * (1.0 + cold.result->x.norm()));
  }
}

// When the optimum moves to another vertex between two ticks, the previous active set needs
// many removals; past Settings::warm_start_drop_limit the solve restarts with the previous
// sides entering first. Both ways give the cold answer; the restart bounds the worst tick.
// (Changes of 3 % a tick make such ticks common; the mean is about the same both ways.)
// This one runs at the size the drop limit was chosen at (48 variables, 32 equalities, 150
// rows: 16 free dimensions), not at the controller's size: at 48 x 18 x 152 (30 free
// dimensions) the restart does not bound the worst tick on these sequences (52 active-set
// changes with it, 30 without), which is open.
constexpr int kTunedN = 48;
constexpr int kTunedNEq = 32;
constexpr int kTunedNIneq = 150;

TEST(QpWarmStart, MovedVertexRestartBoundsTheWorstTick) {
  constexpr int kN = kTunedN;
  constexpr int kNEq = kTunedNEq;
  constexpr int kNIneq = kTunedNIneq;
  Fixture<kN, kNEq, kNIneq> restarting;
  Fixture<kN, kNEq, kNIneq> dropping;
  Fixture<kN, kNEq, kNIneq> cold;
  dropping.solver->settings().warm_start_drop_limit = -1;  // never restart
  int restarting_worst = 0;
  int dropping_worst = 0;
  for (unsigned seed = 0; seed < 20; ++seed) {
    RandomQpSequence<kN, kNEq, kNIneq> sequence(1000 + seed);
    sequence.get(*cold.problem);
    ASSERT_EQ(restarting.solver->solve(*cold.problem, *restarting.result), QpStatus::optimal);
    ASSERT_EQ(dropping.solver->solve(*cold.problem, *dropping.result), QpStatus::optimal);
    for (int tick = 0; tick < 100; ++tick) {
      sequence.advance(0.03);
      sequence.get(*cold.problem);
      ASSERT_EQ(cold.solver->solve(*cold.problem, *cold.result), QpStatus::optimal);
      for (auto* f : {&restarting, &dropping}) {
        ASSERT_EQ(f->solver->solve(*cold.problem, f->result->active_set, *f->result),
                  QpStatus::optimal)
            << "seed " << seed << " tick " << tick;
        ASSERT_LE(f->result->kkt.max(), kCertified);
        ASSERT_LE((f->result->x - cold.result->x).norm(),
                  1e-7 * (1.0 + cold.result->x.norm()));
      }
      restarting_worst = std::max(restarting_worst, restarting.result->iterations);
      dropping_worst = std::max(dropping_worst, dropping.result->iterations);
    }
  }
  std::printf("[ stats    ] 2000 ticks changing 3 %%: worst tick %d active-set changes with the "
              "restart, %d without\n",
              restarting_worst, dropping_worst);
  EXPECT_LT(restarting_worst, dropping_worst);
}

// ---- no heap in a solve

TEST(QpHeap, SolvesDoNotAllocate) {
  Fixture<kN, kNEq, kNIneq> f;
  Fixture<kN, kNEq, kNIneq> cold;
  RandomQpSequence<kN, kNEq, kNIneq> sequence(11);
  sequence.get(*f.problem);
  f.solver->solve(*f.problem, *f.result);
  std::uint64_t allocations = 0;
  int solves = 0;
  for (int tick = 0; tick < 1000; ++tick) {
    sequence.advance(0.01);
    sequence.get(*f.problem);  // the generator may allocate: outside the counted scope
    ergolift::test::HeapCounter counter;
    f.solver->solve(*f.problem, f.result->active_set, *f.result);
    cold.solver->solve(*f.problem, *cold.result);
    allocations += counter.allocations();
    solves += 2;
  }
  // The restart of a poor warm start, and the failure paths.
  {
    ergolift::qp::ActiveSet<kN, kNIneq> initial;
    for (int i = 0; i < kNIneq; i += 2) initial.rows(i) = active_side::lower;
    ergolift::test::HeapCounter counter;
    EXPECT_EQ(f.solver->solve(*f.problem, initial, *f.result), QpStatus::optimal);
    allocations += counter.allocations();
  }
  {
    f.problem->l(0) = 1.0;
    f.problem->u(0) = 0.0;
    ergolift::test::HeapCounter counter;
    EXPECT_EQ(f.solver->solve(*f.problem, *f.result), QpStatus::invalid_input);
    allocations += counter.allocations();
  }
  EXPECT_EQ(allocations, 0u) << "over " << solves << " solves";
  // The counter itself works.
  ergolift::test::HeapCounter counter;
  auto probe = std::make_unique<int>(3);
  EXPECT_GE(counter.allocations(), 1u);
}

}  // namespace
