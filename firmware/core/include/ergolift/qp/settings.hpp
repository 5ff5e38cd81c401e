#pragma once
// Tuning of the dense QP solver. The defaults suit well-scaled problems (entries of order 1
// to 1e3) such as the controller's; they are documented in DenseQpSolver.

namespace ergolift::qp {

struct Settings {
  // Hard cap on active-set changes (constraint additions and removals) in one solve.
  int max_iterations = 200;
  // A side nᵀx ≥ b counts as violated when b − nᵀx > primal_tolerance · max(1, |b|).
  double primal_tolerance = 1e-10;
  // A constraint is linearly dependent on the working set when the part of its normal
  // outside the working set's span is below this fraction of the whole (H⁻¹ metric).
  double dependence_tolerance = 1e-10;
  // An answer is reported optimal only if every scaled KKT residual is at most this;
  // otherwise the status is numerical_failure.
  double certificate_tolerance = 1e-7;
  // Warm start: when the given active set needs more than this many removals before its
  // multipliers are all non-negative, the optimum has moved to another vertex and removing
  // one side at a time wanders (58 iterations at worst on bench_qp's sequences, against 41
  // this way). The solve then restarts from the unconstrained minimum, and the given sides
  // enter first, most violated first, as ordinary iterations. A negative value never restarts.
  int warm_start_drop_limit = 3;
};

}  // namespace ergolift::qp
