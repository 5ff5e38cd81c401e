#pragma once
// Outcome of a QP solve.

#include <cstdint>

namespace ergolift::qp {

// The values are part of the interface (telemetry, logs): never renumber.
enum class QpStatus : std::uint8_t {
  optimal = 0,            // KKT point found and certified by its residuals
  infeasible = 1,         // the constraints admit no point (detected, not timed out)
  iteration_limit = 2,    // Settings::max_iterations active-set changes without an answer
  numerical_failure = 3,  // the answer failed its KKT certificate, or the factorisation broke
  invalid_input = 4,      // NaN/Inf in the data, l > u, H not symmetric positive definite,
                          // or sizes that do not match the solver
};

constexpr const char* to_string(QpStatus status) noexcept {
  switch (status) {
    case QpStatus::optimal: return "optimal";
    case QpStatus::infeasible: return "infeasible";
    case QpStatus::iteration_limit: return "iteration_limit";
    case QpStatus::numerical_failure: return "numerical_failure";
    case QpStatus::invalid_input: return "invalid_input";
  }
  return "unknown";
}

}  // namespace ergolift::qp
