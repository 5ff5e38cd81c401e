// The damped pseudo-inverse of the task-space inverse dynamics (inverse_dynamics.hpp):
// the Moore–Penrose conditions for full-rank tall and wide matrices (up to the damping),
// against a reference computed with Eigen's SVD, and finite through rank loss.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "ergolift/control/inverse_dynamics.hpp"

namespace {

using ergolift::control::damped_pseudo_inverse;

// Through the Gram matrix the error grows with cond(A)², up to ~1e4 for these random
// matrices: tolerances of 1e-7 (a wrong inverse is off by O(1)).
template <int R, int C>
void expect_penrose(const Eigen::Matrix<double, R, C>& A) {
  Eigen::Matrix<double, C, R> P;
  damped_pseudo_inverse<R, C>(A, 1e-12, P);
  const Eigen::MatrixXd reference =
      Eigen::JacobiSVD<Eigen::MatrixXd>(A, Eigen::ComputeThinU | Eigen::ComputeThinV)
          .solve(Eigen::MatrixXd::Identity(R, R));
  EXPECT_LT((P - reference).norm() / reference.norm(), 1e-7);
  EXPECT_LT((A * P * A - A).norm() / A.norm(), 1e-7);
  EXPECT_LT((P * A * P - P).norm() / P.norm(), 1e-7);
  EXPECT_LT((A * P - (A * P).transpose()).norm(), 1e-7);
  EXPECT_LT((P * A - (P * A).transpose()).norm(), 1e-7);
}

}  // namespace

// The controller's sizes: the robot's Λ is tall (24 × 22), the person's wide (24 × 29).
TEST(DampedPseudoInverse, MeetsThePenroseConditionsForTallAndWideMatrices) {
  std::srand(3);
  for (int trial = 0; trial < 20; ++trial) {
    expect_penrose<24, 22>(Eigen::Matrix<double, 24, 22>::Random());
    expect_penrose<24, 29>(Eigen::Matrix<double, 24, 29>::Random());
    expect_penrose<6, 6>(Eigen::Matrix<double, 6, 6>::Random() + 3.0 * Eigen::Matrix<double, 6, 6>::Identity());
    expect_penrose<5, 3>(Eigen::Matrix<double, 5, 3>::Random());
  }
}

TEST(DampedPseudoInverse, StaysFiniteAndSolvesTheRangeThroughRankLoss) {
  // Two equal rows: rank 23 of 24.
  Eigen::Matrix<double, 24, 29> A = Eigen::Matrix<double, 24, 29>::Random();
  A.row(5) = A.row(7);
  Eigen::Matrix<double, 29, 24> P;
  damped_pseudo_inverse<24, 29>(A, 1e-9, P);
  ASSERT_TRUE(P.allFinite());
  // A right-hand side in the range of A is reproduced.
  const Eigen::Matrix<double, 24, 1> b = A * Eigen::Matrix<double, 29, 1>::Random();
  EXPECT_LT((A * (P * b) - b).norm() / b.norm(), 1e-6);
}
