#pragma once
// Rotation matrices from an axis and an angle (Rodrigues' formula), and the exponential map
// of SO(3). Angles in radians.
#include <cmath>

#include <Eigen/Core>

namespace ergolift::spatial {

// Rotation by the angle whose cosine and sine are given, about the unit vector `axis`.
// Taking cos and sin lets a caller that already has them (or needs them elsewhere) skip
// the trigonometry.
inline Eigen::Matrix3d rotation_from_axis_angle(const Eigen::Vector3d& axis, double cos_angle,
                                                double sin_angle) noexcept {
  const double v = 1.0 - cos_angle;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Eigen::Matrix3d R;
  R << cos_angle + v * x * x, v * x * y - sin_angle * z, v * x * z + sin_angle * y,
       v * x * y + sin_angle * z, cos_angle + v * y * y, v * y * z - sin_angle * x,
       v * x * z - sin_angle * y, v * y * z + sin_angle * x, cos_angle + v * z * z;
  return R;
}

inline Eigen::Matrix3d rotation_from_axis_angle(const Eigen::Vector3d& axis,
                                                double angle) noexcept {
  return rotation_from_axis_angle(axis, std::cos(angle), std::sin(angle));
}

// exp(skew(phi)): rotation by |phi| about phi / |phi|; accurate for small |phi|.
inline Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& phi) noexcept {
  const double theta2 = phi.squaredNorm();
  if (theta2 < 1e-16) {
    // Second-order series; the neglected terms are O(|phi|^3) < 1e-24.
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    R(0, 1) = -phi.z(); R(1, 0) = phi.z();
    R(0, 2) = phi.y();  R(2, 0) = -phi.y();
    R(1, 2) = -phi.x(); R(2, 1) = phi.x();
    R += 0.5 * (phi * phi.transpose() - theta2 * Eigen::Matrix3d::Identity());
    return R;
  }
  const double theta = std::sqrt(theta2);
  return rotation_from_axis_angle(phi / theta, std::cos(theta), std::sin(theta));
}

}  // namespace ergolift::spatial
