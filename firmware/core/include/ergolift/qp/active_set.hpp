#pragma once
// Which inequality sides are active: the solver's output, and the warm start of the next solve.

#include <cstdint>

#include <Eigen/Core>

namespace ergolift::qp {

// Values stored in ActiveSet::rows and ActiveSet::bounds.
namespace active_side {
inline constexpr std::int8_t inactive = 0;
inline constexpr std::int8_t lower = -1;  // the row (or variable) sits on its lower bound
inline constexpr std::int8_t upper = 1;   // the row (or variable) sits on its upper bound
}  // namespace active_side

template <int N, int NIneq>
struct ActiveSet {
  Eigen::Matrix<std::int8_t, NIneq, 1> rows;  // one entry per row of A
  Eigen::Matrix<std::int8_t, N, 1> bounds;    // one entry per variable bound

  ActiveSet() noexcept { clear(); }

  void resize(int n, int n_ineq) {
    rows.resize(n_ineq);
    bounds.resize(n);
    clear();
  }
  void clear() noexcept {
    rows.setZero();
    bounds.setZero();
  }
  [[nodiscard]] int size() const noexcept {
    int count = 0;
    for (Eigen::Index i = 0; i < rows.size(); ++i) count += rows(i) != active_side::inactive;
    for (Eigen::Index i = 0; i < bounds.size(); ++i) count += bounds(i) != active_side::inactive;
    return count;
  }
};

}  // namespace ergolift::qp
