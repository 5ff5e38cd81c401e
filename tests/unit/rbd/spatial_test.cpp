#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "ergolift/spatial/axis_angle.hpp"
#include "ergolift/spatial/rotation_log.hpp"
#include "ergolift/spatial/skew.hpp"
#include "ergolift/spatial/spatial_cross.hpp"
#include "ergolift/spatial/wrench_transform.hpp"

namespace sp = ergolift::spatial;

TEST(Spatial, SkewIsCrossProductAndVeeInvertsIt) {
  const Eigen::Vector3d a(0.3, -1.2, 2.0), b(-0.7, 0.4, 1.1);
  EXPECT_LT((sp::skew(a) * b - a.cross(b)).norm(), 1e-15);
  EXPECT_LT((sp::vee(sp::skew(a)) - a).norm(), 1e-15);
}

TEST(Spatial, AxisAngleMatchesEigen) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  for (double angle : {-3.0, -0.4, 0.0, 1e-9, 0.7, 3.1}) {
    const Eigen::Matrix3d R_ref = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((sp::rotation_from_axis_angle(axis, angle) - R_ref).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((sp::rotation_exp(angle * axis) - R_ref).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(Spatial, LogInvertsExpUpToPi) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    // Angles spread over [0, pi), including tiny ones and ones within 1e-7 of pi.
    const double angle = i < 10 ? 1e-10 * i : (i > 190 ? M_PI - 1e-7 * (200 - i) : M_PI * std::abs(u(rng)));
    const Eigen::Vector3d phi = angle * axis;
    EXPECT_LT((sp::rotation_log(sp::rotation_exp(phi)) - phi).norm(), 1e-9) << "angle " << angle;
  }
}

TEST(Spatial, WrenchTransformMovesMomentLikeCrossProduct) {
  // A force f at B has the moment (p_B - p_A) x f about A.
  const Eigen::Vector3d p_A(0.1, 0.2, 0.3), p_B(-0.5, 1.0, 0.4), f(1.0, -2.0, 3.0), tau(0.1, 0.0, -0.2);
  Eigen::Matrix<double, 6, 1> w;
  w << f, tau;
  const Eigen::Matrix<double, 6, 1> w_A = sp::wrench_transform_inertial(p_A, p_B) * w;
  EXPECT_LT((w_A.head<3>() - f).norm(), 1e-15);
  EXPECT_LT((w_A.tail<3>() - (tau + (p_B - p_A).cross(f))).norm(), 1e-15);
  // With a rotation: coordinates in B rotated to A.
  const Eigen::Matrix3d R_AB = sp::rotation_exp(Eigen::Vector3d(0.3, -0.2, 0.9));
  const Eigen::Vector3d p_AB = R_AB.transpose() * Eigen::Vector3d(0.4, 0.1, -0.2);
  const Eigen::Matrix<double, 6, 1> w2 = sp::wrench_transform(R_AB, p_AB) * w;
  EXPECT_LT((w2.head<3>() - R_AB * f).norm(), 1e-15);
  EXPECT_LT((w2.tail<3>() - (R_AB * tau + p_AB.cross(R_AB * f))).norm(), 1e-15);
}

TEST(Spatial, ForceCrossIsMinusTransposedMotionCross) {
  sp::Vector6d v, x, y;
  v << 0.3, -0.1, 0.7, 1.2, -0.4, 0.5;
  x << 0.2, 0.9, -0.3, 0.1, 0.6, -0.8;
  y << -0.5, 0.4, 0.2, 0.7, -0.1, 0.3;
  // <force_cross(v) y, x> = -<y, motion_cross(v) x>
  EXPECT_NEAR(sp::force_cross(v, y).dot(x), -y.dot(sp::motion_cross(v, x)), 1e-15);
}
