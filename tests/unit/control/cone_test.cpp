// The closed-form contact wrench cone of a rectangle: wrenches made by forces at the
// corners, each inside its friction pyramid, are inside; wrenches that tip, slide or
// twist the contact are outside.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "ergolift/control/contact_cone.hpp"

namespace {

using namespace ergolift::control;

constexpr ConeParameters kFoot{1.0 / 3.0, 1.0 / 75.0, 10.0, -0.07, 0.12, -0.045, 0.05};

Eigen::Matrix<double, 6, 1> wrench(double fx, double fy, double fz, double tx, double ty,
                                   double tz) {
  return (Eigen::Matrix<double, 6, 1>() << fx, fy, fz, tx, ty, tz).finished();
}

TEST(ContactCone, CornerForcesInsideFrictionPyramidsAreInside) {
  ConeMatrix C;
  ConeVector d;
  contact_cone(kFoot, C, d);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double corners[4][2] = {{kFoot.x_min, kFoot.y_min}, {kFoot.x_min, kFoot.y_max},
                                {kFoot.x_max, kFoot.y_min}, {kFoot.x_max, kFoot.y_max}};
  for (int trial = 0; trial < 5000; ++trial) {
    Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
    for (const auto& c : corners) {
      const double fz = 5.0 + 100.0 * unit(rng);
      const Eigen::Vector3d f((2 * unit(rng) - 1) * kFoot.friction * fz,
                              (2 * unit(rng) - 1) * kFoot.friction * fz, fz);
      w.head<3>() += f;
      w.tail<3>() += Eigen::Vector3d(c[0], c[1], 0.0).cross(f);
    }
    const ConeVector slack = d - C * w;
    // Rows 0-16 hold for every such wrench (16: the normal force is at least 20 N here).
    EXPECT_GE(slack.head<17>().minCoeff(), -1e-9) << w.transpose();
  }
}

TEST(ContactCone, TippingSlidingAndTwistingAreOutside) {
  ConeMatrix C;
  ConeVector d;
  contact_cone(kFoot, C, d);
  const double fz = 200.0;
  auto inside = [&](const Eigen::Matrix<double, 6, 1>& w) { return (C * w - d).maxCoeff() <= 0.0; };
  // The CoP at the rectangle's centre: inside.
  const double cx = 0.5 * (kFoot.x_min + kFoot.x_max), cy = 0.5 * (kFoot.y_min + kFoot.y_max);
  EXPECT_TRUE(inside(wrench(0, 0, fz, cy * fz, -cx * fz, 0)));
  // CoP 1 mm beyond each edge (tau = p x f with f = [0, 0, fz]: tau_x = y fz, tau_y = -x fz).
  EXPECT_FALSE(inside(wrench(0, 0, fz, (kFoot.y_max + 1e-3) * fz, -cx * fz, 0)));
  EXPECT_FALSE(inside(wrench(0, 0, fz, (kFoot.y_min - 1e-3) * fz, -cx * fz, 0)));
  EXPECT_FALSE(inside(wrench(0, 0, fz, cy * fz, -(kFoot.x_max + 1e-3) * fz, 0)));
  EXPECT_FALSE(inside(wrench(0, 0, fz, cy * fz, -(kFoot.x_min - 1e-3) * fz, 0)));
  // Sliding: tangential force beyond mu fz.
  const Eigen::Matrix<double, 6, 1> centred = wrench(0, 0, fz, cy * fz, -cx * fz, 0);
  EXPECT_TRUE(inside(centred + wrench(0.99 * kFoot.friction * fz, 0, 0, 0, 0, 0)));
  EXPECT_FALSE(inside(centred + wrench(1.01 * kFoot.friction * fz, 0, 0, 0, 0, 0)));
  // Twisting beyond the torsional bound.
  EXPECT_TRUE(inside(centred + wrench(0, 0, 0, 0, 0, 0.99 * kFoot.torsional_friction * fz)));
  EXPECT_FALSE(inside(centred + wrench(0, 0, 0, 0, 0, 1.01 * kFoot.torsional_friction * fz)));
  // Lifting off: a normal force below the minimum.
  EXPECT_FALSE(inside(wrench(0, 0, 9.0, 9.0 * cy, -9.0 * cx, 0)));
}

TEST(ContactCone, RotatesWithTheContactFrame) {
  ConeMatrix C, C_world;
  ConeVector d;
  contact_cone(kFoot, C, d);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  rotate_cone(C, R, C_world);
  const Eigen::Matrix<double, 6, 1> w_local = wrench(5, -3, 150, 1, -2, 0.5);
  Eigen::Matrix<double, 6, 1> w_world;
  w_world << R * w_local.head<3>(), R * w_local.tail<3>();
  EXPECT_LT((C * w_local - C_world * w_world).norm(), 1e-9);
}

}  // namespace
