#pragma once
// Helpers for the model tests: load a URDF with urdfdom, place every link at zero joint
// positions, and measure masses, inertias and geometry.

#include <gtest/gtest.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ergolift::test {

inline Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
          .normalized()
          .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

// World poses of every link, the root at the identity; revolute joints not in `q` are at zero.
inline std::map<std::string, Eigen::Isometry3d> link_poses(
    const urdf::ModelInterface& model, const std::map<std::string, double>& q) {
  std::map<std::string, Eigen::Isometry3d> poses;
  std::vector<urdf::LinkConstSharedPtr> stack{model.getRoot()};
  poses[model.getRoot()->name] = Eigen::Isometry3d::Identity();
  while (!stack.empty()) {
    const auto link = stack.back();
    stack.pop_back();
    for (const auto& child : link->child_links) {
      const auto joint = child->parent_joint;
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (const auto it = q.find(joint->name); it != q.end()) {
        motion.linear() = Eigen::AngleAxisd(it->second, Eigen::Vector3d(joint->axis.x,
                                                                         joint->axis.y,
                                                                         joint->axis.z))
                              .toRotationMatrix();
      }
      poses[child->name] =
          poses[link->name] * to_eigen(joint->parent_to_joint_origin_transform) * motion;
      stack.push_back(child);
    }
  }
  return poses;
}

// World poses of every link at zero joint positions, the root at the identity.
inline std::map<std::string, Eigen::Isometry3d> zero_pose(const urdf::ModelInterface& model) {
  return link_poses(model, {});
}

inline double total_mass(const urdf::ModelInterface& model) {
  double m = 0;
  for (const auto& [name, link] : model.links_) {
    if (link->inertial) m += link->inertial->mass;
  }
  return m;
}

inline int count_joints(const urdf::ModelInterface& model, int type) {
  int n = 0;
  for (const auto& [name, joint] : model.joints_) n += joint->type == type ? 1 : 0;
  return n;
}

// Inertia tensor about the centre of mass in link axes (the inertial origin's rotation applied).
inline Eigen::Matrix3d link_inertia(const urdf::Inertial& in) {
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Matrix3d r = to_eigen(in.origin).linear();
  return r * i * r.transpose();
}

// Vertical extent [min z, max z] of one collision shape placed at `pose`.
inline std::pair<double, double> z_extent(const urdf::Geometry& g, const Eigen::Isometry3d& pose) {
  const double zc = pose.translation().z();
  const Eigen::Matrix3d r = pose.linear();
  double half = 0;
  if (g.type == urdf::Geometry::BOX) {
    const auto& b = static_cast<const urdf::Box&>(g);
    half = std::abs(r(2, 0)) * b.dim.x / 2 + std::abs(r(2, 1)) * b.dim.y / 2 +
           std::abs(r(2, 2)) * b.dim.z / 2;
  } else if (g.type == urdf::Geometry::CYLINDER) {
    const auto& c = static_cast<const urdf::Cylinder&>(g);
    const double az = std::abs(r(2, 2));
    half = az * c.length / 2 + c.radius * std::sqrt(std::max(0.0, 1 - az * az));
  } else if (g.type == urdf::Geometry::SPHERE) {
    half = static_cast<const urdf::Sphere&>(g).radius;
  }
  return {zc - half, zc + half};
}

// Lowest and highest point of all collision geometry at zero joint positions.
inline std::pair<double, double> z_range(const urdf::ModelInterface& model) {
  const auto poses = zero_pose(model);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& [name, link] : model.links_) {
    for (const auto& c : link->collision_array) {
      const auto [a, b] = z_extent(*c->geometry, poses.at(name) * to_eigen(c->origin));
      lo = std::min(lo, a);
      hi = std::max(hi, b);
    }
  }
  return {lo, hi};
}

// Every inertia is positive definite, satisfies the triangle inequality, and every link with
// geometry has mass; links without inertia (frames, helper links between revolute joints)
// have no geometry.
inline void expect_inertias(const urdf::ModelInterface& m) {
  for (const auto& [name, link] : m.links_) {
    if (!link->inertial) {
      EXPECT_TRUE(link->collision_array.empty() && link->visual_array.empty()) << name;
      continue;
    }
    EXPECT_GT(link->inertial->mass, 0.0) << name;
    const Eigen::Matrix3d inertia = link_inertia(*link->inertial);
    const Eigen::Vector3d d =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
    EXPECT_GT(d.minCoeff(), 0.0) << name;
    const double tol = 1e-12 * d.maxCoeff();
    EXPECT_GE(d(0) + d(1), d(2) - tol) << name;
    EXPECT_GE(d(1) + d(2), d(0) - tol) << name;
    EXPECT_GE(d(0) + d(2), d(1) - tol) << name;
    EXPECT_FALSE(link->collision_array.empty()) << name;
    EXPECT_EQ(link->collision_array.size(), link->visual_array.size()) << name;
  }
}

}  // namespace ergolift::test
