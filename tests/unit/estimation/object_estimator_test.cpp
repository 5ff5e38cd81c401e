// ObjectEstimator: at the grasp it returns the pose it was given; moved as one rigid body
// (both agents' bases and the box by the same transform), the estimate moves with them
// exactly while both agents' hands count; with one agent's two hands alone, the estimate puts
// those hands' points where they are; translated at a common velocity, its twist is that
// velocity; and an update allocates nothing.
#include <gtest/gtest.h>

#include <vector>

#include <Eigen/Geometry>

#include "ergolift/estimation/object_estimator.hpp"
#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift;
using S = gen::paper::Scenario;

struct Scene {
  rbd::Configuration<S::Robot> q_robot;
  rbd::Configuration<S::Human> q_human;
  Eigen::Vector3d p_IO{0.0, 0.02, 0.55};
  Eigen::Matrix3d R_IO = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Scene() {
    for (int j = 0; j < S::Robot::n_joints; ++j) q_robot.s(j) = 0.2 * std::sin(0.9 * j);
    for (int j = 0; j < S::Human::n_joints; ++j) q_human.s(j) = 0.2 * std::cos(0.7 * j);
    q_robot.p_IB = {-0.5, 0.0, 0.6};
    q_human.p_IB = {0.5, 0.0, 0.9};
    q_human.R_IB = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  void move(const Eigen::Isometry3d& T) {
    q_robot.p_IB = T * q_robot.p_IB;
    q_robot.R_IB = T.linear() * q_robot.R_IB;
    q_human.p_IB = T * q_human.p_IB;
    q_human.R_IB = T.linear() * q_human.R_IB;
    p_IO = T * p_IO;
    R_IO = T.linear() * R_IO;
  }
};

TEST(ObjectEstimator, MovesWithTheWholeSceneAsOneRigidBody) {
  for (const double w : {0.25, 0.5, 0.75}) {
    Scene scene;
    estimation::ObjectEstimator<S> estimator;
    estimator.reset(scene.q_robot, scene.q_human, scene.p_IO, scene.R_IO, w);
    const rbd::Velocity<S::Robot> nu_r = rbd::Velocity<S::Robot>::Zero();
    const rbd::Velocity<S::Human> nu_h = rbd::Velocity<S::Human>::Zero();
    estimator.update(scene.q_robot, nu_r, scene.q_human, nu_h);
    EXPECT_LT((estimator.position() - scene.p_IO).norm(), 1e-12) << "w " << w;
    EXPECT_LT((estimator.rotation() - scene.R_IO).norm(), 1e-12) << "w " << w;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.3, 1.0).normalized())).toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.3, -0.2, 0.1);
    scene.move(T);
    estimator.update(scene.q_robot, nu_r, scene.q_human, nu_h);
    EXPECT_LT((estimator.position() - scene.p_IO).norm(), 1e-12) << "w " << w;
    EXPECT_LT((estimator.rotation() - scene.R_IO).norm(), 1e-12) << "w " << w;
  }
}

TEST(ObjectEstimator, OneAgentsHandsAlonePutTheirPointsWhereTheyAre) {
  for (const double w : {0.0, 1.0}) {
    Scene scene;
    estimation::ObjectEstimator<S> estimator;
    estimator.reset(scene.q_robot, scene.q_human, scene.p_IO, scene.R_IO, w);
    // Where each hand point sits in the box frame at the grasp.
    rbd::Workspace<S::Robot> wr;
    rbd::Workspace<S::Human> wh;
    auto points = [&](const Scene& sc, std::vector<Eigen::Vector3d>& out) {
      rbd::forward_kinematics<S::Robot>(sc.q_robot, wr);
      rbd::forward_kinematics<S::Human>(sc.q_human, wh);
      out.clear();
      for (const auto& c : S::contacts)
        if (c.kind == control::ContactKind::grasp && (c.agent == control::Agent::robot) == (w == 1.0))
          out.push_back(c.agent == control::Agent::robot ? rbd::frame_position<S::Robot>(wr, c.frame)
                                                         : rbd::frame_position<S::Human>(wh, c.frame));
    };
    std::vector<Eigen::Vector3d> at_grasp, moved;
    points(scene, at_grasp);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1.0, 0.5, 0.2).normalized()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(-0.1, 0.2, 0.05);
    scene.move(T);
    points(scene, moved);
    estimator.update(scene.q_robot, rbd::Velocity<S::Robot>::Zero(), scene.q_human, rbd::Velocity<S::Human>::Zero());
    ASSERT_EQ(moved.size(), 2u);
    Scene start;
    for (std::size_t k = 0; k < 2; ++k) {
      const Eigen::Vector3d d = start.R_IO.transpose() * (at_grasp[k] - start.p_IO);
      EXPECT_LT((estimator.position() + estimator.rotation() * d - moved[k]).norm(), 1e-9) << "w " << w << " hand " << k;
    }
  }
}

TEST(ObjectEstimator, ACommonTranslationIsTheBoxsTwistAndAllocatesNothing) {
  Scene scene;
  estimation::ObjectEstimator<S> estimator;
  estimator.reset(scene.q_robot, scene.q_human, scene.p_IO, scene.R_IO, 0.5);
  const Eigen::Vector3d v(0.1, -0.05, 0.2);
  rbd::Velocity<S::Robot> nu_r = rbd::Velocity<S::Robot>::Zero();
  rbd::Velocity<S::Human> nu_h = rbd::Velocity<S::Human>::Zero();
  nu_r.head<3>() = v;
  nu_h.head<3>() = v;
  test::HeapCounter counter;
  estimator.update(scene.q_robot, nu_r, scene.q_human, nu_h);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_LT((estimator.twist().head<3>() - v).norm(), 1e-12);
  EXPECT_LT(estimator.twist().tail<3>().norm(), 1e-12);
}

TEST(ObjectEstimator, TheRobotsHandsPullTheHandleLineTowardsWhereTheyHoldIt) {
  // The robot's hands rotate the handle line (its arms move) while the person's stay: with
  // w = 1 the estimate's handle line is the robot's, with w = 0 it is the person's.
  Scene scene;
  for (const double w : {0.0, 1.0}) {
    estimation::ObjectEstimator<S> estimator;
    estimator.reset(scene.q_robot, scene.q_human, scene.p_IO, scene.R_IO, w);
    rbd::Configuration<S::Robot> turned = scene.q_robot;
    turned.R_IB = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    estimator.update(turned, rbd::Velocity<S::Robot>::Zero(), scene.q_human, rbd::Velocity<S::Human>::Zero());
    const double turned_by = Eigen::AngleAxisd(estimator.rotation() * scene.R_IO.transpose()).angle();
    if (w == 0.0) EXPECT_LT(turned_by, 1e-12);
    else EXPECT_GT(turned_by, 1e-3);
  }
}

}  // namespace
