#pragma once
// Wrench transform as in the paper (after Traversaro 2016): a wrench [f; tau] acting at the
// origin of frame B, with coordinates in B, has the coordinates X_AB * [f; tau] at the
// origin of A, with coordinates in A:
//   X_AB = [ R_AB              0    ]
//          [ skew(p_AB) * R_AB R_AB ]
// where p_AB is the position of B's origin relative to A's origin, coordinates in A.
// With both frames oriented as the inertial frame (mixed representation) this is
//   X = [ I 0; skew(p_B - p_A) I ].
#include <Eigen/Core>

#include "ergolift/spatial/skew.hpp"

namespace ergolift::spatial {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

inline Matrix6d wrench_transform(const Eigen::Matrix3d& R_AB, const Eigen::Vector3d& p_AB) noexcept {
  Matrix6d X;
  X.topLeftCorner<3, 3>() = R_AB;
  X.topRightCorner<3, 3>().setZero();
  X.bottomLeftCorner<3, 3>() = skew(p_AB) * R_AB;
  X.bottomRightCorner<3, 3>() = R_AB;
  return X;
}

// Both frames oriented as the inertial frame (mixed representation); p_A, p_B are their
// origins in inertial coordinates.
inline Matrix6d wrench_transform_inertial(const Eigen::Vector3d& p_A, const Eigen::Vector3d& p_B) noexcept {
  return wrench_transform(Eigen::Matrix3d::Identity(), (p_B - p_A).eval());
}

}  // namespace ergolift::spatial
