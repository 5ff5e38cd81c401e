#pragma once
// The person's postures at the box's handles (host/sim/loop human_postures.hpp), checked on
// a generated scenario S independently of the solver: every sole where it was, each hand at
// its handle, the centre of mass above the soles' centre, joints within their limits, and a
// squat (knees bent, the pelvis near upright); handles out of reach fail clearly.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "ergolift/config/standing_scene.hpp"
#include "ergolift/sim/human_postures.hpp"

namespace ergolift::test {

template <class S>
void expect_human_posture_at_handles(const codegen::Scenario& scenario, const config::ArmJoints& robot_arms,
                                     const config::ArmJoints& human_arms) {
  using Human = typename S::Human;
  using Object = typename S::Object;
  const auto scene = config::StandingScene<S>::make(scenario, robot_arms, human_arms, 0.60, 0.6);
  std::vector<Eigen::Vector3d> handles;
  std::vector<int> grips, feet;
  for (const auto& c : S::contacts) {
    if (c.agent != control::Agent::human) continue;
    if (c.kind == control::ContactKind::grasp) {
      grips.push_back(c.frame);
      handles.push_back(scene.inputs.q_object.p_IB +
                        Eigen::Map<const Eigen::Vector3d>(Object::p_BF[c.object_frame].data()));
    } else {
      feet.push_back(c.frame);
    }
  }
  const rbd::Configuration<Human> q0 = scene.inputs.q_human;
  const rbd::Configuration<Human> q = sim::human_posture_at<S>(q0, handles);
  rbd::Workspace<Human> ws0, ws;
  rbd::forward_kinematics<Human>(q0, ws0);
  rbd::forward_kinematics<Human>(q, ws);
  Eigen::Vector2d support = Eigen::Vector2d::Zero();
  for (int f : feet) {
    const Eigen::Isometry3d X0 = rbd::frame_pose<Human>(ws0, f), X = rbd::frame_pose<Human>(ws, f);
    EXPECT_LT((X.translation() - X0.translation()).norm(), 1e-7) << "sole " << f;
    EXPECT_LT(Eigen::AngleAxisd(X.linear() * X0.linear().transpose()).angle(), 1e-7) << "sole " << f;
    support += X.translation().head<2>() / static_cast<double>(feet.size());
  }
  for (std::size_t k = 0; k < grips.size(); ++k)
    EXPECT_LT((rbd::frame_position<Human>(ws, grips[k]) - handles[k]).norm(), 1e-7) << "hand " << k;
  EXPECT_LT((rbd::center_of_mass<Human>(ws).template head<2>() - support).norm(), 1e-7);
  int bent_knees = 0;
  for (int j = 0; j < Human::n_joints; ++j) {
    EXPECT_GE(q.s(j), Human::joint_limits[j].lower - 1e-12) << Human::joint_names[j];
    EXPECT_LE(q.s(j), Human::joint_limits[j].upper + 1e-12) << Human::joint_names[j];
    if (std::string_view(Human::joint_names[j]).find("nee") != std::string_view::npos)
      bent_knees += std::abs(q.s(j)) > 0.5;
  }
  EXPECT_EQ(bent_knees, 2);  // a squat: both knees past 0.5 rad
  // The pelvis turns less than 0.5 rad from the standing scene's (no stoop).
  EXPECT_LT(Eigen::AngleAxisd(q.R_IB * q0.R_IB.transpose()).angle(), 0.5);

  // Handles 3 m up are out of reach: a clear error naming the residual.
  std::vector<Eigen::Vector3d> high = handles;
  for (auto& p : high) p.z() = 3.0;
  try {
    (void)sim::human_posture_at<S>(q0, high);
    ADD_FAILURE() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("stay"), std::string::npos) << e.what();
  }
}

}  // namespace ergolift::test
