#pragma once
// Small geometric and statistical measures of the closed loop (measures.cpp).
#include <vector>

#include <Eigen/Core>

namespace ergolift::sim::measures {

// Rotation vector of R (log map).
Eigen::Vector3d log_so3(const Eigen::Matrix3d& R);
// Signed distance of p to the boundary of the convex hull of `pts` (positive inside).
double hull_margin(std::vector<Eigen::Vector2d> pts, const Eigen::Vector2d& p);
// The q-quantile of v (nearest rank); 0 for an empty v.
double percentile(std::vector<double> v, double q);

}  // namespace ergolift::sim::measures
