// Dynamical IK on synthetic recordings of the project's 29-DoF human (paper scenario) and of
// the reference humanSubject03 model (31 driven joints): accuracy without and with noise,
// joint limits, recovery after a 100 ms drop-out of every sensor, allocation-free update.
#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <string>

#include <gtest/gtest.h>

#include "ergolift/gen/paper/human/model.hpp"
#include "ergolift/gen/perception_reference/human/model.hpp"
#include "ergolift/perception/mvnx.hpp"
#include "ergolift/test/heap_counter.hpp"
#include "ik_support.hpp"

namespace {

using namespace ergolift::perception;
using ergolift::perception::test::run_synthetic;
using Project = ergolift::gen::paper::human::Model;
using Reference = ergolift::gen::perception_reference::human::Model;
constexpr double kDeg = M_PI / 180.0;

template <class Model>
class IkTest : public ::testing::Test {};
using Models = ::testing::Types<Project, Reference>;
TYPED_TEST_SUITE(IkTest, Models);

template <class Model>
std::string label() {
  return Model::n_joints == 29 ? "29-DoF project human" : "humanSubject03 (31 joints)";
}

void print(const std::string& what, const ergolift::perception::test::RunErrors& e) {
  std::printf("[ figures ] %s: joint RMS %.4f deg, max %.4f deg, base position %.2f mm, "
              "base orientation %.4f deg, residual max %.3g, %d frames\n",
              what.c_str(), e.joint_rms / kDeg, e.joint_max / kDeg, 1e3 * e.base_position_max,
              e.base_orientation_max / kDeg, e.residual_max, e.frames);
}

TYPED_TEST(IkTest, TracksNoiselessMotionWithinOneDegree) {
  SyntheticSettings s;
  s.rate = 100.0;
  s.duration = 6.0;
  const auto e = run_synthetic<TypeParam>(SyntheticHuman<TypeParam>::default_motion(7), s, 0.5);
  print(label<TypeParam>(), e);
  EXPECT_LE(e.joint_rms, 1.0 * kDeg);
  EXPECT_LE(e.joint_max, 2.0 * kDeg);
  EXPECT_LE(e.base_position_max, 0.01);  // the pelvis follows the stance foot
  EXPECT_LE(e.base_orientation_max, 1.0 * kDeg);
  EXPECT_TRUE(e.limits_respected);
}

TYPED_TEST(IkTest, ErrorStaysBoundedWithNoiseAndBias) {
  SyntheticSettings s;
  s.rate = 100.0;
  s.duration = 6.0;
  s.noise.orientation_sigma = 0.5 * kDeg;
  s.noise.gyro_sigma = 0.02;
  s.noise.gyro_bias_sigma = 0.01;
  s.noise.acc_sigma = 0.05;
  s.noise.wrench_sigma = 2.0;
  s.noise.seed = 3;
  const auto e = run_synthetic<TypeParam>(SyntheticHuman<TypeParam>::default_motion(11), s, 0.5);
  print(label<TypeParam>() + " with noise", e);
  EXPECT_LE(e.joint_rms, 3.0 * kDeg);
  EXPECT_LE(e.base_position_max, 0.03);
  EXPECT_TRUE(e.limits_respected);
}

TYPED_TEST(IkTest, RespectsJointLimitsWhenTheMotionExceedsThem) {
  SyntheticSettings s;
  s.rate = 100.0;
  s.duration = 4.0;
  // Three times the default amplitude drives most joints well past their limits.
  const auto e = run_synthetic<TypeParam>(SyntheticHuman<TypeParam>::default_motion(5, 3.0), s, 0.5);
  EXPECT_TRUE(e.limits_respected);
}

TYPED_TEST(IkTest, RecoversAfterA100msDropOutOfEverySensor) {
  SyntheticSettings s;
  s.rate = 100.0;
  s.duration = 6.0;
  s.dropouts.push_back({3.0, 0.1, -1});
  const auto motion = SyntheticHuman<TypeParam>::default_motion(13);
  const auto during = run_synthetic<TypeParam>(motion, s, 3.0, 3.1);
  const auto after = run_synthetic<TypeParam>(motion, s, 3.6);
  print(label<TypeParam>() + " during the drop-out", during);
  print(label<TypeParam>() + " from 0.5 s after the drop-out", after);
  EXPECT_LE(after.joint_rms, 1.0 * kDeg);
  EXPECT_LE(after.joint_max, 2.0 * kDeg);
  EXPECT_TRUE(after.limits_respected);
}

TYPED_TEST(IkTest, UpdateDoesNotAllocate) {
  using Model = TypeParam;
  SyntheticSettings s;
  s.duration = 0.5;
  ergolift::rbd::Configuration<Model> q0;
  SyntheticHuman<Model> human(SyntheticHuman<Model>::default_motion(1), q0, ergolift::rbd::frame_index<Model>("l_sole"));
  const auto sensors = ergolift::perception::test::imu_frames<Model>();
  Recording rec = human.record(sensors, {}, s);
  auto ik = std::make_unique<DynamicalIk<Model>>();
  for (const auto& name : sensors) ASSERT_TRUE(ik->add_sensor(ergolift::rbd::frame_index<Model>(name)));
  ASSERT_TRUE(ik->add_contact(ergolift::rbd::frame_index<Model>("l_sole")));
  ik->reset(human.configuration(0.0));
  ergolift::test::HeapCounter counter;
  for (const auto& f : rec.frames) {
    const IkResult r = ik->update(0.01, f.imus, 1u);
    ASSERT_NE(r.status, IkStatus::bad_time_step);
  }
  EXPECT_EQ(counter.allocations(), 0u);
}

TYPED_TEST(IkTest, KeepsTheStateWithoutValidSensorsAndRejectsBadTimeSteps) {
  using Model = TypeParam;
  auto ik = std::make_unique<DynamicalIk<Model>>();
  ASSERT_TRUE(ik->add_sensor(ergolift::rbd::frame_index<Model>(ergolift::perception::test::imu_frames<Model>()[0])));
  std::vector<ImuSample> none(1);
  EXPECT_EQ(ik->update(0.01, none, 0u).status, IkStatus::no_valid_sensor);
  none[0].valid = true;
  EXPECT_EQ(ik->update(0.0, none, 0u).status, IkStatus::bad_time_step);
  EXPECT_EQ(ik->update(std::nan(""), none, 0u).status, IkStatus::bad_time_step);
  EXPECT_FALSE(ik->add_sensor(-1));
  EXPECT_FALSE(ik->add_sensor(Model::n_frames));
}

// The reference human through an MVNX file written here (segment orientations, positions,
// angular velocities, free accelerations), read back and estimated: legs still, so both
// feet stay in contact (MVNX has no shoes), upper body and trunk moving.
TEST(IkFromMvnx, ReferenceHumanTracksWithinOneDegree) {
  using Model = Reference;
  auto motion = SyntheticHuman<Model>::default_motion(17);
  for (int j = 0; j < Model::n_joints; ++j) {
    const std::string_view n = Model::joint_names[j];
    if (n.find("Hip") != n.npos || n.find("Knee") != n.npos || n.find("Ankle") != n.npos) motion[j].amplitude = 0.0;
  }
  ergolift::rbd::Configuration<Model> q0;
  q0.p_IB = {0.0, 0.0, 1.0};
  SyntheticHuman<Model> human(motion, q0, ergolift::rbd::frame_index<Model>("l_sole"));
  SyntheticSettings s;
  s.rate = 60.0;
  s.duration = 4.0;
  std::vector<ergolift::rbd::Configuration<Model>> truth;
  const auto sensors = ergolift::perception::test::imu_frames<Model>();
  const Recording synthetic = human.record(sensors, {}, s, &truth);

  Mvnx m;
  m.frame_rate = s.rate;
  std::vector<std::pair<std::string, std::string>> mapping;
  for (const auto& f : sensors) {
    m.segments.push_back(f.substr(0, f.size() - 4));
    mapping.push_back({m.segments.back(), f});
  }
  m.sensors = m.segments;
  for (std::size_t i = 0; i < synthetic.frames.size(); ++i) {
    MvnxFrame f;
    f.t = synthetic.frames[i].t;
    f.index = static_cast<int>(i);
    for (std::size_t k = 0; k < sensors.size(); ++k) {
      const ImuSample& x = synthetic.frames[i].imus[k];
      const Eigen::Matrix3d R = x.q_IS.toRotationMatrix();
      f.segment_orientation.push_back(x.q_IS);
      f.segment_position.push_back(human.frame_pose(f.t, ergolift::rbd::frame_index<Model>(sensors[k])).translation());
      f.segment_angular_velocity.push_back(R * x.omega_S);
      f.sensor_free_acceleration.push_back(R * x.acc_S - Eigen::Vector3d(0, 0, 9.81));
    }
    m.frames.push_back(f);
  }
  const auto path = std::filesystem::temp_directory_path() / ("ergolift_ik_" + std::to_string(::getpid()) + ".mvnx");
  write_mvnx(path.string(), m);
  Recording rec = to_recording(read_mvnx(path.string()), mapping, false, path.string());
  std::filesystem::remove(path);

  auto est = std::make_unique<HumanEstimator<Model>>(rec, HumanEstimatorSettings{}, path.string());
  ergolift::msg::HumanState state;
  double sum2 = 0.0;
  long n = 0;
  for (std::size_t i = 0; i < rec.frames.size(); ++i) {
    ASSERT_TRUE(est->step(rec.frames[i], state));
    if (rec.frames[i].t < 0.5) continue;
    for (int j = 0; j < Model::n_joints; ++j) {
      const double d = est->ik().configuration().s[j] - truth[i].s[j];
      sum2 += d * d;
      ++n;
    }
  }
  const double rms = std::sqrt(sum2 / n);
  std::printf("[ figures ] humanSubject03 from MVNX at 60 Hz: joint RMS %.4f deg\n", rms / kDeg);
  EXPECT_LE(rms, 1.0 * kDeg);
  EXPECT_EQ(est->diagnostics().total(), 0u);
}

// Too few sensors for the arm: only the pelvis and the hand. The arm's joints are then
// redundant (the normal equations are singular without damping); the damped solve stays
// finite and bounded, reaches the hand's orientation and keeps the joint limits.
TYPED_TEST(IkTest, DampingKeepsARedundantChainBounded) {
  using Model = TypeParam;
  const bool project = Model::n_joints == 29;
  const int pelvis = ergolift::rbd::frame_index<Model>(project ? "pelvis_imu" : "Pelvis_imu");
  const int hand = ergolift::rbd::frame_index<Model>(project ? "l_hand_imu" : "LeftHand_imu");
  ASSERT_GE(pelvis, 0);
  ASSERT_GE(hand, 0);
  ergolift::rbd::Configuration<Model> q0, target;
  target.s = SyntheticHuman<Model>(SyntheticHuman<Model>::default_motion(21), q0).joints(0.7);
  ergolift::rbd::Workspace<Model> ws;
  ergolift::rbd::forward_kinematics<Model>(target, ws);
  std::vector<ImuSample> m(2);
  m[0].valid = m[1].valid = true;
  m[0].q_IS = Eigen::Quaterniond(ergolift::rbd::frame_pose<Model>(ws, pelvis).linear());
  m[1].q_IS = Eigen::Quaterniond(ergolift::rbd::frame_pose<Model>(ws, hand).linear());
  auto ik = std::make_unique<DynamicalIk<Model>>();
  ik->add_sensor(pelvis);
  ik->add_sensor(hand);
  ik->reset(q0);
  double max_speed = 0.0;
  for (int i = 0; i < 300; ++i) {
    const IkResult r = ik->update(0.01, m, 0u);
    ASSERT_TRUE(ik->velocity().allFinite());
    ASSERT_TRUE(std::isfinite(r.residual));
    max_speed = std::max(max_speed, ik->velocity().template tail<Model::n_joints>().cwiseAbs().maxCoeff());
  }
  ergolift::rbd::forward_kinematics<Model>(ik->configuration(), ws);
  const Eigen::AngleAxisd e(m[1].q_IS.toRotationMatrix() * ergolift::rbd::frame_pose<Model>(ws, hand).linear().transpose());
  std::printf("[ figures ] %s, pelvis and hand only: hand orientation error %.4f deg, max joint speed %.2f rad/s\n",
              label<Model>().c_str(), e.angle() / kDeg, max_speed);
  EXPECT_LE(e.angle(), 1.0 * kDeg);
  EXPECT_LE(max_speed, 20.0);
  for (int j = 0; j < Model::n_joints; ++j) {
    EXPECT_GE(ik->configuration().s[j], Model::joint_limits[j].lower);
    EXPECT_LE(ik->configuration().s[j], Model::joint_limits[j].upper);
  }
}

}  // namespace
