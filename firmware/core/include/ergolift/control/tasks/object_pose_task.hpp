#pragma once
// The object's pose task (paper, Section IV): six rows of A f = b, Newton–Euler about the
// object's CoM with the hands applying −f_i at the handles, for the acceleration of a PD
// toward the pose the person's hands carry it to (position) and the orientation it had at
// activation.
#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "ergolift/control/agent_dynamics.hpp"
#include "ergolift/control/coupled_sizes.hpp"
#include "ergolift/control/tasks/wrench_transport.hpp"
#include "ergolift/spatial/skew.hpp"

namespace ergolift::control::tasks {

struct ObjectPoseGains {
  Vector6d K_p;  // position then orientation
  Vector6d K_d;
};

struct ObjectPoseErrors {
  Eigen::Vector3d e_p;  // p_IO − p_IO,des
  Eigen::Vector3d e_R;  // sk(R_IO R_IO,desᵀ)ᵛ
};

// Writes the six rows (A_rows: 6 × n_wrench, b_rows: 6) of the grasps (is_grasp, per
// global contact) and returns the pose errors. R_IO and the mixed twist nu_O are the
// object's measured state; p_IO,des and v_IO,des its desired origin's position and
// velocity; g_I the gravity acceleration.
// Always inlined into CollaborativeController::assemble_tasks: the arithmetic, including
// which products and sums are contracted into FMAs under -march=native, is then that of
// the same expressions written there (a solve's results do not depend on the split).
template <class Object, int NC, class RowsA, class RowsB>
[[gnu::always_inline]] inline ObjectPoseErrors object_pose(const ObjectDynamics<Object, NC>& obj, const Eigen::Matrix3d& R_IO,
                             const Vector6d& nu_O, const Eigen::Vector3d& p_IO_des,
                             const Eigen::Vector3d& v_IO_des, const Eigen::Matrix3d& R_IO_des,
                             const ObjectPoseGains& gains,
                             const std::array<bool, static_cast<std::size_t>(NC)>& is_grasp,
                             const Eigen::Vector3d& g_I, RowsA&& A_rows, RowsB&& b_rows) noexcept {
  const Eigen::Vector3d p_IO = obj.ws.p_IB[0];
  const Eigen::Vector3d v_IO = nu_O.template head<3>();
  const Eigen::Vector3d w_IO = nu_O.template tail<3>();
  ObjectPoseErrors e;
  e.e_p = p_IO - p_IO_des;
  e.e_R = spatial::vee(R_IO * R_IO_des.transpose());
  Vector6d a_star;  // desired acceleration of the origin (mixed)
  a_star.template head<3>() = -gains.K_d.template head<3>().cwiseProduct(v_IO - v_IO_des) -
                              gains.K_p.template head<3>().cwiseProduct(e.e_p);
  a_star.template tail<3>() = -gains.K_d.template tail<3>().cwiseProduct(w_IO) -
                              gains.K_p.template tail<3>().cwiseProduct(e.e_R);
  // Newton–Euler about the object's CoM: the hands apply −f_i at the handles.
  const Eigen::Vector3d& p_IG = obj.p_IG;
  const Eigen::Matrix3d R_IB = obj.ws.R_IB[0];
  const Eigen::Map<const Eigen::Matrix<double, 6, 1>> I6(Object::I_C[0].data());
  Eigen::Matrix3d I_C;
  I_C << I6(0), I6(3), I6(4), I6(3), I6(1), I6(5), I6(4), I6(5), I6(2);
  const Eigen::Matrix3d I_G_world = R_IB * I_C * R_IB.transpose();
  // Classical acceleration of the CoM from the origin's desired acceleration.
  const Eigen::Vector3d r_OG = p_IG - p_IO;
  const Eigen::Vector3d a_IG = a_star.template head<3>() +
                               a_star.template tail<3>().cross(r_OG) +
                               w_IO.cross(w_IO.cross(r_OG));
  for (int i = 0; i < NC; ++i)
    if (is_grasp[i])
      A_rows.template block<6, 6>(0, 6 * i) = -wrench_transport(obj.X_IH[i].translation(), p_IG);
  b_rows.template head<3>() = Object::total_mass * (a_IG - g_I);
  b_rows.template tail<3>() = I_G_world * a_star.template tail<3>() +
                              w_IO.cross(I_G_world * w_IO);
  return e;
}

}  // namespace ergolift::control::tasks
