#pragma once
// The 6×6 matrix that moves a wrench from the point it acts at to the point the force
// tasks sum their wrenches about (a CoM), both in the inertial frame.
#include <Eigen/Core>

#include "ergolift/spatial/skew.hpp"

namespace ergolift::control::tasks {

// (Always inlined, as the tasks are.)
// C X^P = [I 0; S(p_IP − p_IC) I]: a wrench [force; moment] at P seen at C.
[[gnu::always_inline]] inline Eigen::Matrix<double, 6, 6> wrench_transport(const Eigen::Vector3d& p_IP,
                                                    const Eigen::Vector3d& p_IC) noexcept {
  Eigen::Matrix<double, 6, 6> X = Eigen::Matrix<double, 6, 6>::Identity();
  X.template bottomLeftCorner<3, 3>() = spatial::skew(p_IP - p_IC);
  return X;
}

}  // namespace ergolift::control::tasks
