#pragma once
// The layout of the coupled static problem for one box height (the scenario has no
// placement section): the box frame at (0, 0, height) with the inertial axes, its handle
// frames, and each agent's feet on the floor facing the other agent's handles, centred a
// standoff behind its own. Also the frames the contact wrench cones are expressed in. The
// static problem (static_problem.hpp) places itself again at every height.
#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "ergolift/contract/contacts.hpp"
#include "ergolift/rbd/center_of_mass.hpp"
#include "ergolift/rbd/forward_kinematics.hpp"

namespace ergolift::planner {

template <class S>
struct Placement {
  using Object = typename S::Object;
  static constexpr int nc = S::n_contacts;

  double height = 0.0;
  Eigen::Isometry3d X_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d c_box = Eigen::Vector3d::Zero();  // the box's centre of mass
  std::array<Eigen::Isometry3d, nc> X_handle;       // grasps: the handle frame on the box
  std::array<Eigen::Isometry3d, nc> X_foot;         // feet: the sole's pose on the floor
  std::array<Eigen::Matrix3d, nc> R_cone;           // each contact's cone frame (inertial)
  // Per agent (0 robot, 1 human): the base position and orientation that put its zero
  // posture's feet on their floor poses.
  Eigen::Vector3d p_nominal[2];
  Eigen::Matrix3d R_nominal[2];

  // Box pose, handle frames, feet targets and cone frames for a box height. R_handle_cone
  // turns each grasp's handle frame into its cone frame (z into the hand).
  void place(double box_height, const std::array<Eigen::Matrix3d, nc>& R_handle_cone,
             double robot_standoff, double human_standoff) {
    height = box_height;
    rbd::Configuration<Object> qo;
    qo.p_IB = Eigen::Vector3d(0, 0, box_height);
    rbd::Workspace<Object> wso;
    rbd::forward_kinematics<Object>(qo, wso);
    X_box = rbd::frame_pose<Object>(wso, 0);
    c_box = rbd::center_of_mass<Object>(wso);
    Eigen::Vector3d mid[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    int count[2] = {0, 0};
    for (int i = 0; i < nc; ++i) {
      const auto& t = S::contacts[i];
      if (t.kind != control::ContactKind::grasp) continue;
      X_handle[i] = rbd::frame_pose<Object>(wso, t.object_frame);
      R_cone[i] = X_handle[i].linear() * R_handle_cone[i];
      const int a = t.agent == control::Agent::robot ? 0 : 1;
      mid[a] += X_handle[i].translation();
      ++count[a];
    }
    for (int a = 0; a < 2; ++a)
      if (count[a]) mid[a] /= count[a];
    Eigen::Vector3d u = mid[1] - mid[0];
    u.z() = 0;
    if (u.norm() < 1e-9) u = Eigen::Vector3d::UnitX();
    u.normalize();
    place_agent<typename S::Robot>(0, control::Agent::robot, std::atan2(u.y(), u.x()),
                                   mid[0] - robot_standoff * u);
    place_agent<typename S::Human>(1, control::Agent::human, std::atan2(-u.y(), -u.x()),
                                   mid[1] + human_standoff * u);
  }

 private:
  // Feet of agent a on the floor: facing yaw, centred below `centre`, spaced as at zero.
  template <class M>
  void place_agent(int a, control::Agent who, double yaw, Eigen::Vector3d centre) {
    rbd::Configuration<M> q0;
    rbd::Workspace<M> ws0;
    rbd::forward_kinematics<M>(q0, ws0);
    Eigen::Vector3d mid = Eigen::Vector3d::Zero(), fwd = Eigen::Vector3d::Zero();
    int feet = 0;
    for (int i = 0; i < nc; ++i)
      if (S::contacts[i].agent == who && S::contacts[i].kind == control::ContactKind::foot) {
        const auto X = rbd::frame_pose<M>(ws0, S::contacts[i].frame);
        mid += X.translation();
        fwd += X.linear().col(0);
        ++feet;
      }
    double turn = yaw;
    if (feet) {
      mid /= feet;
      turn = yaw - std::atan2(fwd.y(), fwd.x());
    }
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    R_nominal[a] = Rz;
    centre.z() = 0.0;
    Eigen::Vector3d& p = p_nominal[a];
    p = centre - Rz * mid;
    for (int i = 0; i < nc; ++i)
      if (S::contacts[i].agent == who && S::contacts[i].kind == control::ContactKind::foot) {
        const auto X = rbd::frame_pose<M>(ws0, S::contacts[i].frame);
        X_foot[i].linear() = Rz * X.linear();
        X_foot[i].translation() = p + Rz * X.translation();
        R_cone[i] = X_foot[i].linear();
      }
  }
};

}  // namespace ergolift::planner
