// Evaluates the generated kernels of the robot at a bent posture: forward kinematics, the
// mass matrix, the gravity torques and the centre of mass, and checks what must hold for any
// floating-base robot: M symmetric positive definite, and the gravity wrench on the base
// equal to the robot's weight acting at its centre of mass. Exit 0 when it holds.
#include <cmath>
#include <cstdio>

#include <Eigen/Cholesky>

#include "ergolift/gen/own_robot/robot/model.hpp"
#include "ergolift/rbd/algorithms.hpp"

int main() {
  using Model = ergolift::gen::own_robot::robot::Model;
  namespace rbd = ergolift::rbd;
  rbd::Configuration<Model> q;
  q.p_IB = Eigen::Vector3d(0.1, -0.2, 0.6);
  q.R_IB = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int j = 0; j < Model::n_joints; ++j)
    q.s(j) = 0.5 * (Model::joint_limits[j].lower + Model::joint_limits[j].upper);

  rbd::Workspace<Model> ws;
  rbd::forward_kinematics<Model>(q, ws);
  rbd::MassMatrix<Model> M;
  rbd::mass_matrix<Model>(ws, M);
  rbd::Velocity<Model> g;
  rbd::gravity_torques<Model>(ws, g);
  const Eigen::Vector3d c = rbd::center_of_mass<Model>(ws);

  // The base's coordinates carry the whole weight, at the centre of mass (mixed velocity:
  // base origin's velocity and the angular velocity, in the inertial frame).
  const Eigen::Vector3d f = -Model::total_mass * Eigen::Map<const Eigen::Vector3d>(Model::gravity.data());
  const Eigen::Vector3d tau = (c - q.p_IB).cross(f);
  const double asymmetry = (M - M.transpose()).cwiseAbs().maxCoeff();
  const bool positive_definite = Eigen::LLT<rbd::MassMatrix<Model>>(M).info() == Eigen::Success;
  const double force_error = (g.head<3>() - f).norm();
  const double torque_error = (g.segment<3>(3) - tau).norm();

  std::printf("own_robot: %d bodies, %d joints, %d velocities, mass %.3f kg\n", Model::n_bodies,
              Model::n_joints, Model::nv, Model::total_mass);
  std::printf("centre of mass %.4f %.4f %.4f m\n", c.x(), c.y(), c.z());
  std::printf("M: asymmetry %.1e, positive definite %s; gravity on the base: force error %.1e N, "
              "torque error %.1e N m\n",
              asymmetry, positive_definite ? "yes" : "no", force_error, torque_error);
  const double scale = Model::total_mass * 9.81;
  const bool ok = asymmetry < 1e-12 && positive_definite && force_error < 1e-9 * scale &&
                  torque_error < 1e-9 * scale;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
