#pragma once
// Everything a caller needs to use and to certify one QP answer.

#include <limits>

#include <Eigen/Core>

#include "ergolift/qp/active_set.hpp"
#include "ergolift/qp/kkt.hpp"
#include "ergolift/qp/status.hpp"

namespace ergolift::qp {

template <int N, int NEq, int NIneq>
struct Result {
  QpStatus status = QpStatus::invalid_input;
  Eigen::Matrix<double, N, 1> x;        // the solution (meaningful when status is optimal)
  Eigen::Matrix<double, NEq, 1> y_eq;   // multipliers, sign convention of kkt.hpp
  Eigen::Matrix<double, NIneq, 1> y;
  Eigen::Matrix<double, N, 1> y_x;
  ActiveSet<N, NIneq> active_set;       // feed back as the next solve's warm start
  double objective = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;                   // active-set changes (see DenseQpSolver)
  KktResiduals kkt;                     // computed for every status except invalid_input

  Result() noexcept {
    x.setZero();
    y_eq.setZero();
    y.setZero();
    y_x.setZero();
  }

  void resize(int n, int n_eq, int n_ineq) {
    x.setZero(n);
    y_eq.setZero(n_eq);
    y.setZero(n_ineq);
    y_x.setZero(n);
    active_set.resize(n, n_ineq);
  }
};

}  // namespace ergolift::qp
