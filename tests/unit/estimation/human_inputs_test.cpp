// control::human_inputs: a person's state as the stream publishes it becomes the controller's
// inputs. Each foot's wrench at its sole, split between the shoe's two force-torque frames
// as the shoes would measure it, comes back at the sole exactly; the pose, twist, joints and
// momentum rate pass through; another person (a joint count not the scenario's) is refused;
// a sample without shoe data keeps the previous wrenches; no allocation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "ergolift/control/human_inputs.hpp"
#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift;
using S = gen::paper::Scenario;
using Human = S::Human;

TEST(HumanInputs, TheShoesWrenchesComeBackAtTheSolesAndTheStatePassesThrough) {
  control::ShoeFrames shoes;
  ASSERT_TRUE(control::find_shoe_frames<S>(control::kDefaultShoeFrames, shoes));
  EXPECT_EQ(shoes.foot[0], shoes.foot[1]);  // both left shoe sensors feed one foot
  EXPECT_NE(shoes.foot[0], shoes.foot[2]);
  rbd::Configuration<Human> q;
  q.p_IB = {0.5, 0.1, 0.9};
  q.R_IB = Eigen::AngleAxisd(M_PI - 0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int j = 0; j < Human::n_joints; ++j) q.s(j) = 0.1 * std::sin(j);
  rbd::Workspace<Human> ws;
  rbd::forward_kinematics<Human>(q, ws);
  std::array<int, 2> sole{};
  int n = 0;
  for (const auto& c : S::contacts)
    if (c.agent == control::Agent::human && c.kind == control::ContactKind::foot) sole[n++] = c.frame;
  // The wrench each sole carries, and what the shoe frames would measure of it.
  const Eigen::Matrix<double, 6, 1> w_left = (Eigen::Matrix<double, 6, 1>() << 3, -2, 400, 5, -7, 1).finished();
  const Eigen::Matrix<double, 6, 1> w_right = (Eigen::Matrix<double, 6, 1>() << -1, 4, 350, -3, 6, 2).finished();
  msg::HumanState x;
  x.n_joints = Human::n_joints;
  x.flags = msg::kShoesValid;
  x.source_stamp_ns = 1'500'000'000;
  const Eigen::Quaterniond quat(q.R_IB);
  x.quat_IB = {quat.w(), quat.x(), quat.y(), quat.z()};
  for (int i = 0; i < 3; ++i) x.p_IB[i] = q.p_IB[i];
  x.v_IB = {0.1, 0.2, 0.3};
  x.omega_IB = {0.01, 0.02, 0.03};
  for (int j = 0; j < Human::n_joints; ++j) {
    x.s[j] = q.s(j);
    x.s_dot[j] = 0.05 * j;
  }
  x.momentum_rate_G = {1, 2, 3, 4, 5, 6};
  for (int k = 0; k < 4; ++k) {
    const auto& w = shoes.foot[k] == 0 ? w_left : w_right;
    const Eigen::Vector3d f = 0.5 * w.head<3>();
    const Eigen::Vector3d p_ft = rbd::frame_position<Human>(ws, shoes.frame[k]);
    const Eigen::Vector3d p_sole = rbd::frame_position<Human>(ws, sole[shoes.foot[k]]);
    const Eigen::Vector3d tau = 0.5 * w.tail<3>() + (p_sole - p_ft).cross(f);
    x.shoe_wrench[k] = {f.x(), f.y(), f.z(), tau.x(), tau.y(), tau.z()};
  }
  auto in = std::make_unique<control::ControllerInputs<S>>();
  rbd::Workspace<Human> scratch;
  test::HeapCounter counter;
  ASSERT_EQ(control::human_inputs<S>(x, shoes, scratch, *in), control::HumanInputStatus::ok);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_LT((in->shoe_wrenches.segment<6>(0) - w_left).norm(), 1e-9);
  EXPECT_LT((in->shoe_wrenches.segment<6>(6) - w_right).norm(), 1e-9);
  EXPECT_LT((in->q_human.R_IB - q.R_IB).norm(), 1e-12);
  EXPECT_EQ(in->q_human.p_IB, q.p_IB);
  EXPECT_EQ(in->q_human.s, q.s);
  EXPECT_DOUBLE_EQ(in->nu_human(2), 0.3);
  EXPECT_DOUBLE_EQ(in->nu_human(5), 0.03);
  EXPECT_DOUBLE_EQ(in->nu_human(6 + 3), 0.15);
  EXPECT_DOUBLE_EQ(in->human_momentum_rate(5), 6.0);
  EXPECT_DOUBLE_EQ(in->human_timestamp, 1.5);

  // Without shoe data the previous wrenches stay; another person is refused.
  x.flags = 0;
  x.shoe_wrench[0] = {1e6, 0, 0, 0, 0, 0};
  EXPECT_EQ(control::human_inputs<S>(x, shoes, scratch, *in), control::HumanInputStatus::no_shoes);
  EXPECT_LT((in->shoe_wrenches.segment<6>(0) - w_left).norm(), 1e-9);
  x.n_joints = 48;
  EXPECT_EQ(control::human_inputs<S>(x, shoes, scratch, *in), control::HumanInputStatus::joint_count);
}

TEST(HumanInputs, ShoeFramesThatAreNotThePersonsFeetAreRefused) {
  control::ShoeFrames shoes;
  EXPECT_FALSE(control::find_shoe_frames<S>({"l_shoe_front_ft", "l_shoe_rear_ft", "r_shoe_front_ft", "nope"}, shoes));
  EXPECT_FALSE(control::find_shoe_frames<S>({"l_shoe_front_ft", "l_shoe_rear_ft", "r_shoe_front_ft", "l_hand"}, shoes));
}

}  // namespace
