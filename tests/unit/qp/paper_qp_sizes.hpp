#pragma once
// The size of the controller's QP on the paper scenario, which the "paper size" QP tests
// use: CollaborativeController<Scenario>::Solver takes its sizes from CoupledSizes, so
// these are the sizes the solver runs at in the controller (one wrench per contact, the
// three force tasks' equalities, the contact cones' rows).
#include "ergolift/control/coupled_sizes.hpp"
#include "ergolift/gen/paper/scenario.hpp"

namespace ergolift::qp::test_support {

using PaperSizes = control::CoupledSizes<gen::paper::Scenario>;
inline constexpr int kN = PaperSizes::n_wrench;
inline constexpr int kNEq = PaperSizes::n_equalities;
inline constexpr int kNIneq = PaperSizes::n_inequalities;
// The free dimensions the equalities leave: at most this many sides are active at once.
inline constexpr int kNFree = kN - kNEq;
static_assert(kNEq <= kN, "random feasible problems need no more equalities than variables");

}  // namespace ergolift::qp::test_support
