#pragma once
// KKT residuals that certify a QP answer, independently of how it was computed.
//
// Multiplier convention (one multiplier per row, sign tells the side):
//   H x + g + A_eqᵀ y_eq + Aᵀ y + y_x = 0,
//   y_i < 0 only where row i sits on its lower bound, y_i > 0 only on its upper bound
//   (the same for y_x and the variable bounds).
//
// Every residual is scaled, so that 1e-8 means "correct to about eight digits":
//   stationarity     ‖Hx + g + A_eqᵀy_eq + Aᵀy + y_x‖∞ / max(1, ‖Hx‖∞, ‖g‖∞, ‖A_eqᵀy_eq‖∞, ‖Aᵀy‖∞, ‖y_x‖∞)
//   primal           max(‖A_eq x − b_eq‖∞, bound violations of A x and of x) / P,
//                    P = max(1, ‖A_eq x‖∞, ‖b_eq‖∞, ‖A x‖∞, ‖x‖∞)
//   dual             max |y_i| over multipliers that push against an absent (infinite) bound
//                    / max(1, ‖y_eq‖∞, ‖y‖∞, ‖y_x‖∞)
//   complementarity  max |y_i| · (distance of row i to the bound y_i points at) / (Y · P),
//                    Y = max(1, ‖y‖∞, ‖y_x‖∞)

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "ergolift/qp/problem.hpp"

namespace ergolift::qp {

struct KktResiduals {
  double stationarity = std::numeric_limits<double>::infinity();
  double primal_feasibility = std::numeric_limits<double>::infinity();
  double dual_feasibility = std::numeric_limits<double>::infinity();
  double complementarity = std::numeric_limits<double>::infinity();

  [[nodiscard]] double max() const noexcept {
    return std::max(std::max(stationarity, primal_feasibility),
                    std::max(dual_feasibility, complementarity));
  }
};

namespace detail {

// Violation and complementarity of one row value v with bounds [lo, hi] and multiplier y.
inline void accumulate_row(double v, double lo, double hi, double y, double& primal,
                           double& dual, double& complementarity) noexcept {
  primal = std::max(primal, std::max(lo - v, v - hi));
  if (y > 0.0) {
    if (std::isinf(hi)) {
      dual = std::max(dual, y);
    } else {
      complementarity = std::max(complementarity, y * std::abs(hi - v));
    }
  } else if (y < 0.0) {
    if (std::isinf(lo)) {
      dual = std::max(dual, -y);
    } else {
      complementarity = std::max(complementarity, -y * std::abs(v - lo));
    }
  }
}

template <typename Derived>
double inf_norm(const Eigen::MatrixBase<Derived>& v) noexcept {
  return v.size() == 0 ? 0.0 : v.template lpNorm<Eigen::Infinity>();
}

}  // namespace detail

// The matrix-vector products that the residuals need.
template <int N, int NEq, int NIneq>
struct KktProducts {
  Eigen::Matrix<double, N, 1> hx;       // H x
  Eigen::Matrix<double, N, 1> aeq_t_y;  // A_eqᵀ y_eq
  Eigen::Matrix<double, N, 1> a_t_y;    // Aᵀ y
  Eigen::Matrix<double, NEq, 1> aeq_x;  // A_eq x
  Eigen::Matrix<double, NIneq, 1> a_x;  // A x
};

// Residuals of (x, y_eq, y, y_x) for problem p, from the products (a solver that has some
// of them already, or can form Aᵀy from its active rows only, saves passes over A and H).
template <int N, int NEq, int NIneq>
KktResiduals kkt_residuals_from_products(const Problem<N, NEq, NIneq>& p,
                                         const Eigen::Matrix<double, N, 1>& x,
                                         const Eigen::Matrix<double, NEq, 1>& y_eq,
                                         const Eigen::Matrix<double, NIneq, 1>& y,
                                         const Eigen::Matrix<double, N, 1>& y_x,
                                         const KktProducts<N, NEq, NIneq>& products) noexcept {
  const auto& [hx, aeq_t_y, a_t_y, aeq_x, a_x] = products;
  KktResiduals k;
  using detail::inf_norm;
  const double stationarity_scale =
      std::max({1.0, inf_norm(hx), inf_norm(p.g), inf_norm(aeq_t_y), inf_norm(a_t_y),
                inf_norm(y_x)});
  k.stationarity = inf_norm(hx + p.g + aeq_t_y + a_t_y + y_x) / stationarity_scale;

  double primal = p.A_eq.rows() == 0 ? 0.0 : inf_norm(aeq_x - p.b_eq);
  double dual = 0.0;
  double complementarity = 0.0;
  for (Eigen::Index i = 0; i < a_x.size(); ++i) {
    detail::accumulate_row(a_x(i), p.l(i), p.u(i), y(i), primal, dual, complementarity);
  }
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    detail::accumulate_row(x(i), p.lx(i), p.ux(i), y_x(i), primal, dual, complementarity);
  }
  const double primal_scale =
      std::max({1.0, inf_norm(aeq_x), inf_norm(p.b_eq), inf_norm(a_x), inf_norm(x)});
  const double multiplier_scale = std::max({1.0, inf_norm(y_eq), inf_norm(y), inf_norm(y_x)});
  const double bound_multiplier_scale = std::max({1.0, inf_norm(y), inf_norm(y_x)});
  k.primal_feasibility = primal / primal_scale;
  k.dual_feasibility = dual / multiplier_scale;
  k.complementarity = complementarity / (bound_multiplier_scale * primal_scale);
  if (!std::isfinite(k.max())) {
    k = KktResiduals{};  // all infinite: NaN never certifies anything
  }
  return k;
}

// Residuals of (x, y_eq, y, y_x) for problem p, independent of any solver.
// Allocation-free for fixed sizes.
template <int N, int NEq, int NIneq>
KktResiduals compute_kkt_residuals(const Problem<N, NEq, NIneq>& p,
                                   const Eigen::Matrix<double, N, 1>& x,
                                   const Eigen::Matrix<double, NEq, 1>& y_eq,
                                   const Eigen::Matrix<double, NIneq, 1>& y,
                                   const Eigen::Matrix<double, N, 1>& y_x) noexcept {
  KktProducts<N, NEq, NIneq> products;
  products.hx.noalias() = p.H * x;
  products.aeq_t_y.noalias() = p.A_eq.transpose() * y_eq;
  products.a_t_y.noalias() = p.A.transpose() * y;
  products.aeq_x.noalias() = p.A_eq * x;
  products.a_x.noalias() = p.A * x;
  return kkt_residuals_from_products(p, x, y_eq, y, y_x, products);
}

}  // namespace ergolift::qp
