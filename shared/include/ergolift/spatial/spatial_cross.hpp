#pragma once
// Cross products of 6D vectors in [linear; angular] order (twists [v; omega], wrenches
// [f; tau]), both at the same point and in the same coordinates:
//   motion_cross(v1) * v2 : rate of change of twist v2 carried along by twist v1,
//   force_cross(v1) * w   : rate of change of wrench w carried along by twist v1,
// force_cross(v) == -motion_cross(v)^T.
#include <Eigen/Core>

namespace ergolift::spatial {

using Vector6d = Eigen::Matrix<double, 6, 1>;

inline Vector6d motion_cross(const Vector6d& v1, const Vector6d& v2) noexcept {
  const Eigen::Vector3d lin1 = v1.head<3>(), ang1 = v1.tail<3>();
  const Eigen::Vector3d lin2 = v2.head<3>(), ang2 = v2.tail<3>();
  Vector6d out;
  out.head<3>() = ang1.cross(lin2) + lin1.cross(ang2);
  out.tail<3>() = ang1.cross(ang2);
  return out;
}

inline Vector6d force_cross(const Vector6d& v, const Vector6d& w) noexcept {
  const Eigen::Vector3d lin = v.head<3>(), ang = v.tail<3>();
  const Eigen::Vector3d f = w.head<3>(), tau = w.tail<3>();
  Vector6d out;
  out.head<3>() = ang.cross(f);
  out.tail<3>() = ang.cross(tau) + lin.cross(f);
  return out;
}

}  // namespace ergolift::spatial
