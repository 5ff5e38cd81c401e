#pragma once
// Logarithm of SO(3): the rotation vector phi (|phi| <= pi) with rotation_exp(phi) == R.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace ergolift::spatial {

inline Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) noexcept {
  const Eigen::Vector3d w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin(theta) u
  const double cos_theta = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const double sin_theta = 0.5 * w.norm();
  const double theta = std::atan2(sin_theta, cos_theta);
  if (cos_theta > -0.9) {
    // theta / (2 sin theta), with its series near 0.
    const double k = theta < 1e-6 ? 0.5 + theta * theta / 12.0 : 0.5 * theta / sin_theta;
    return k * w;
  }
  // Near pi: the axis from the symmetric part, R + R^T = 2 cos(theta) I + 2 (1 - cos) u u^T.
  const Eigen::Matrix3d B = 0.5 * (R + R.transpose()) - cos_theta * Eigen::Matrix3d::Identity();
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Eigen::Vector3d u = B.col(k) / std::sqrt(std::max(B(k, k), 1e-300));
  u.normalize();
  if (u.dot(w) < 0.0) u = -u;  // the sign is fixed by the antisymmetric part
  return theta * u;
}

}  // namespace ergolift::spatial
