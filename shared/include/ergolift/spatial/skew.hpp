#pragma once
// Skew-symmetric matrix of a 3-vector and its inverse: skew(a) * b == a.cross(b).
#include <Eigen/Core>

namespace ergolift::spatial {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) noexcept {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(),
       a.z(), 0.0, -a.x(),
       -a.y(), a.x(), 0.0;
  return S;
}

// Inverse of skew() on its skew-symmetric part: vee(skew(a)) == a for every a, and for a
// general matrix the vector of 0.5 * (S - S^T).
inline Eigen::Vector3d vee(const Eigen::Matrix3d& S) noexcept {
  return 0.5 * Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

}  // namespace ergolift::spatial
