// The generator writes the size of the controller's QP into each scenario header
// (Scenario::qp_variables, qp_equalities, qp_inequalities: what tools and tests size their
// problems by without the controller), while the controller sizes its solver from
// CoupledSizes<Scenario>. These checks fail, at compile time, if the two drift apart for
// the scenarios built here (the paper's and the reference models).
#include "ergolift/gen/control_reference/controller.hpp"
#include "ergolift/gen/paper/controller.hpp"
// (first: the controllers are compiled once, in their own libraries)
#include <gtest/gtest.h>

namespace {

using ergolift::control::CollaborativeController;
using ergolift::control::CoupledSizes;

// The QP sizes of the generated scenario S, of CoupledSizes<S> and of the controller's
// solver problem, all three the same.
template <class S>
constexpr bool generated_qp_sizes_match() {
  using Sizes = CoupledSizes<S>;
  using Problem = typename CollaborativeController<S>::Solver::ProblemType;
  constexpr int solver_variables = decltype(Problem::H)::RowsAtCompileTime;
  constexpr int solver_equalities = decltype(Problem::A_eq)::RowsAtCompileTime;
  constexpr int solver_inequalities = decltype(Problem::A)::RowsAtCompileTime;
  return S::qp_variables == Sizes::n_wrench && S::qp_equalities == Sizes::n_equalities &&
         S::qp_inequalities == Sizes::n_inequalities && solver_variables == Sizes::n_wrench &&
         solver_equalities == Sizes::n_equalities &&
         solver_inequalities == Sizes::n_inequalities;
}

using PaperScenario = ergolift::gen::paper::Scenario;
using ReferenceScenario = ergolift::gen::control_reference::Scenario;
static_assert(generated_qp_sizes_match<PaperScenario>(),
              "paper scenario: the generated QP sizes differ from the controller's");
static_assert(generated_qp_sizes_match<ReferenceScenario>(),
              "reference scenario: the generated QP sizes differ from the controller's");

// The same at run time, so that the test list shows the sizes and the check.
template <class S>
void expect_generated_qp_sizes_match() {
  using Sizes = CoupledSizes<S>;
  EXPECT_EQ(S::qp_variables, Sizes::n_wrench);
  EXPECT_EQ(S::qp_equalities, Sizes::n_equalities);
  EXPECT_EQ(S::qp_inequalities, Sizes::n_inequalities);
  EXPECT_TRUE(generated_qp_sizes_match<S>());
}

TEST(ControllerQpSizes, PaperScenarioMatchesTheGeneratedSizes) {
  expect_generated_qp_sizes_match<PaperScenario>();
}

TEST(ControllerQpSizes, ReferenceScenarioMatchesTheGeneratedSizes) {
  expect_generated_qp_sizes_match<ReferenceScenario>();
}

}  // namespace
