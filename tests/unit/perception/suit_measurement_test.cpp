// What the simulated suit and shoes measure (suit_measurement.hpp) on the project's 29-DoF
// human: a still sensor reads -g in its axes; the rates and specific forces from the
// Jacobians agree with SyntheticHuman's finite differences of the poses; each shoe's front
// and rear wrenches transported back give the foot's wrench; the estimator fed with the
// measured frames tracks the true motion within its known accuracy; the noise has the
// stated size and a constant gyro bias.
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "ergolift/gen/paper/human/model.hpp"
#include "ergolift/perception/human_estimator.hpp"
#include "ergolift/perception/suit_layout.hpp"
#include "ergolift/perception/suit_measurement.hpp"
#include "ergolift/perception/synthetic.hpp"

namespace {

using namespace ergolift;
using namespace ergolift::perception;
using Human = gen::paper::human::Model;
using Configuration = rbd::Configuration<Human>;
using Velocity = rbd::Velocity<Human>;
constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd a(R);
  return a.angle() * a.axis();
}

// Mixed velocity by central differences of the configuration: [p_dot; omega_IB; s_dot].
Velocity velocity(SyntheticHuman<Human>& human, double t, double h) {
  const Configuration a = human.configuration(t - h), b = human.configuration(t + h);
  Velocity nu;
  nu.head<3>() = (b.p_IB - a.p_IB) / (2 * h);
  nu.segment<3>(3) = log_so3(b.R_IB * a.R_IB.transpose()) / (2 * h);
  nu.tail<Human::n_joints>() = (b.s - a.s) / (2 * h);
  return nu;
}

struct PersonState {
  Configuration q;
  Velocity nu, nu_dot;
};

PersonState state_at(SyntheticHuman<Human>& human, double t) {
  constexpr double h_nu = 1e-5, h_acc = 1e-3;
  return {human.configuration(t), velocity(human, t, h_nu),
          (velocity(human, t + h_acc, h_nu) - velocity(human, t - h_acc, h_nu)) / (2 * h_acc)};
}

SyntheticHuman<Human> walking_person(unsigned seed) {
  Configuration q0;
  q0.p_IB = {0.0, 0.0, 1.0};
  return SyntheticHuman<Human>(SyntheticHuman<Human>::default_motion(seed), q0, rbd::frame_index<Human>("l_sole"));
}

// The ground carrying the person's weight under the left foot: f = -m g at the sole.
Vector6d standing_wrench() {
  Vector6d w = Vector6d::Zero();
  w[2] = -Human::total_mass * Human::gravity[2];
  return w;
}

TEST(SuitMeasurement, StillSensorReadsMinusGravityInItsAxes) {
  SuitMeasurement<Human> suit(imu_frames<Human>(), default_shoe_channels());
  Configuration q = walking_person(3).configuration(0.7);
  q.R_IB = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const RecordingFrame f = suit.measure(0.7, q, Velocity::Zero(), Velocity::Zero(), Vector6d::Zero(), Vector6d::Zero());
  ASSERT_EQ(f.imus.size(), 16u);
  for (const ImuSample& s : f.imus) {
    ASSERT_TRUE(s.valid);
    EXPECT_LE(s.omega_S.norm(), 1e-15);
    const Eigen::Vector3d up_I = s.q_IS * s.acc_S;  // the specific force back in the inertial frame
    EXPECT_NEAR(up_I.x(), 0.0, 1e-12);
    EXPECT_NEAR(up_I.y(), 0.0, 1e-12);
    EXPECT_NEAR(up_I.z(), 9.81, 1e-12);
  }
}

TEST(SuitMeasurement, AgreesWithFiniteDifferencesOfThePoses) {
  auto human = walking_person(7);
  SyntheticSettings s;
  s.rate = 20.0;
  s.duration = 3.0;
  const Recording fd = human.record(imu_frames<Human>(), {}, s);
  SuitMeasurement<Human> suit(imu_frames<Human>(), {});
  double omega_max = 0.0, acc_max = 0.0, q_max = 0.0;
  for (const RecordingFrame& expected : fd.frames) {
    const PersonState x = state_at(human, expected.t);
    const RecordingFrame f = suit.measure(expected.t, x.q, x.nu, x.nu_dot, Vector6d::Zero(), Vector6d::Zero());
    for (std::size_t k = 0; k < f.imus.size(); ++k) {
      q_max = std::max(q_max, f.imus[k].q_IS.angularDistance(expected.imus[k].q_IS));
      omega_max = std::max(omega_max, (f.imus[k].omega_S - expected.imus[k].omega_S).norm());
      acc_max = std::max(acc_max, (f.imus[k].acc_S - expected.imus[k].acc_S).norm());
    }
  }
  std::printf("[ figures ] suit vs finite differences of the poses: orientation %.2g rad, "
              "angular velocity %.2g rad/s, specific force %.2g m/s^2\n", q_max, omega_max, acc_max);
  EXPECT_LE(q_max, 1e-9);
  EXPECT_LE(omega_max, 1e-6);
  EXPECT_LE(acc_max, 1e-3);
}

TEST(SuitMeasurement, ShoeWrenchesTransportedBackGiveTheFootWrench) {
  SuitMeasurement<Human> suit(imu_frames<Human>(), default_shoe_channels());
  auto human = walking_person(5);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int clamped = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const double t = 0.1 * trial;
    Vector6d w_l, w_r;
    for (int j = 0; j < 6; ++j) {
      w_l[j] = 100.0 * u(rng);
      w_r[j] = 100.0 * u(rng);
    }
    w_l[2] = 400.0 + 300.0 * u(rng);  // pressing on the ground
    if (trial % 5 == 0) w_r.setZero();  // a foot in the air
    const RecordingFrame f = suit.measure(t, human.configuration(t), Velocity::Zero(), Velocity::Zero(), w_l, w_r);
    ASSERT_EQ(f.shoes.size(), 2u);
    const Vector6d* input[2] = {&w_l, &w_r};
    for (int c = 0; c < 2; ++c) {
      const auto& ws = suit.workspace();
      const Eigen::Vector3d p_C = rbd::frame_position<Human>(ws, suit.sole_frame(c));
      Vector6d back = Vector6d::Zero();
      const int ft[2] = {suit.shoe_frames(c).first, suit.shoe_frames(c).second};
      const Vector6d* w_F[2] = {&f.shoes[c].wrench_front, &f.shoes[c].wrench_rear};
      double share[2];
      for (int k = 0; k < 2; ++k) {
        const Eigen::Isometry3d X_IF = rbd::frame_pose<Human>(ws, ft[k]);
        const Eigen::Vector3d f_I = X_IF.linear() * w_F[k]->head<3>();
        back.head<3>() += f_I;
        back.tail<3>() += X_IF.linear() * w_F[k]->tail<3>() + (X_IF.translation() - p_C).cross(f_I);
        share[k] = input[c]->head<3>().norm() > 0.0 ? f_I.norm() / input[c]->head<3>().norm() : 0.5;
      }
      EXPECT_LE((back - *input[c]).norm(), 1e-9 * (1.0 + input[c]->norm())) << "trial " << trial << " shoe " << c;
      EXPECT_NEAR(share[0] + share[1], 1.0, 1e-9);  // each sensor a share of the same force
      if (share[0] < 1e-12 || share[1] < 1e-12) ++clamped;
    }
  }
  EXPECT_GT(clamped, 0);  // some centres of pressure beyond a sensor: one carries it all
}

TEST(SuitMeasurement, CentreOfPressureAtASensorLoadsThatSensorOnly) {
  SuitMeasurement<Human> suit(imu_frames<Human>(), default_shoe_channels());
  auto human = walking_person(5);
  const Configuration q = human.configuration(0.0);
  suit.measure(0.0, q, Velocity::Zero(), Velocity::Zero(), Vector6d::Zero(), Vector6d::Zero());
  const auto& ws = suit.workspace();
  const Eigen::Vector3d p_C = rbd::frame_position<Human>(ws, suit.sole_frame(0));
  const Eigen::Vector3d p_rear = rbd::frame_position<Human>(ws, suit.shoe_frames(0).second);
  // 700 N straight up with its centre of pressure under the rear sensor.
  const Eigen::Vector3d f(0.0, 0.0, 700.0);
  Vector6d w;
  w << f, (p_rear - p_C).cross(f);
  const RecordingFrame m = suit.measure(0.0, q, Velocity::Zero(), Velocity::Zero(), w, Vector6d::Zero());
  EXPECT_LE(m.shoes[0].wrench_front.norm(), 1e-9);
  EXPECT_NEAR(m.shoes[0].wrench_rear.head<3>().norm(), 700.0, 1e-9);
  EXPECT_EQ(m.shoes[1].wrench_front.norm() + m.shoes[1].wrench_rear.norm(), 0.0);  // the right foot in the air
}

TEST(SuitMeasurement, EstimatorTracksTheMeasuredMotion) {
  auto human = walking_person(7);
  SuitMeasurement<Human> suit(imu_frames<Human>(), default_shoe_channels());
  auto estimator = std::make_unique<HumanEstimator<Human>>(suit.header(), HumanEstimatorSettings{}, "suit");
  msg::HumanState state;
  double sum2 = 0.0, max = 0.0;
  long n = 0;
  for (int i = 0; i < 600; ++i) {
    const double t = i / 100.0;
    const PersonState x = state_at(human, t);
    RecordingFrame f = suit.measure(t, x.q, x.nu, x.nu_dot, standing_wrench(), Vector6d::Zero());
    ASSERT_TRUE(estimator->step(f, state));
    EXPECT_EQ(estimator->contact_mask(), 1u);  // the left shoe carries the weight
    if (t < 0.5) continue;
    for (int j = 0; j < Human::n_joints; ++j) {
      const double d = estimator->ik().configuration().s[j] - x.q.s[j];
      sum2 += d * d;
      max = std::max(max, std::abs(d));
      ++n;
    }
  }
  const double rms = std::sqrt(sum2 / n);
  std::printf("[ figures ] estimator on the measured suit: joint RMS %.4f deg, max %.4f deg\n", rms / kDeg, max / kDeg);
  // The estimator's accuracy on noiseless synthetic data (test_perception_ik): RMS about
  // 0.05 deg, max about 0.15 deg; the bounds are those of that test.
  EXPECT_LE(rms, 1.0 * kDeg);
  EXPECT_LE(max, 2.0 * kDeg);
  EXPECT_EQ(estimator->diagnostics().total(), 0u);
  // The shoes carry the weight: no vertical momentum rate, but for the cosine of the
  // estimated foot's tilt error (1e-3 N is a tilt of 0.1 deg).
  EXPECT_NEAR(state.momentum_rate_G[2], 0.0, 1e-3);
}

TEST(SuitMeasurement, NoiseHasTheStatedSizeAndAConstantGyroBias) {
  SyntheticNoise noise;
  noise.orientation_sigma = 0.01;
  noise.gyro_sigma = 0.02;
  noise.gyro_bias_sigma = 0.05;
  noise.acc_sigma = 0.1;
  noise.wrench_sigma = 2.0;
  noise.seed = 4;
  SuitMeasurement<Human> suit(imu_frames<Human>(), default_shoe_channels(), noise);
  SuitMeasurement<Human> exact(imu_frames<Human>(), default_shoe_channels());
  const Configuration q = walking_person(2).configuration(0.3);
  const RecordingFrame truth = exact.measure(0.0, q, Velocity::Zero(), Velocity::Zero(), standing_wrench(), Vector6d::Zero());
  constexpr int kSamples = 2000;
  const std::size_t n_imu = truth.imus.size();
  std::vector<Eigen::Vector3d> gyro_mean(n_imu, Eigen::Vector3d::Zero());
  double angle2 = 0.0, gyro2 = 0.0, acc2 = 0.0, wrench2 = 0.0;
  std::vector<RecordingFrame> frames;
  for (int i = 0; i < kSamples; ++i) {
    frames.push_back(suit.measure(i * 0.01, q, Velocity::Zero(), Velocity::Zero(), standing_wrench(), Vector6d::Zero()));
    for (std::size_t k = 0; k < n_imu; ++k) {
      gyro_mean[k] += frames.back().imus[k].omega_S / kSamples;
      const double a = frames.back().imus[k].q_IS.angularDistance(truth.imus[k].q_IS);
      angle2 += a * a;
      acc2 += (frames.back().imus[k].acc_S - truth.imus[k].acc_S).squaredNorm();
    }
    wrench2 += (frames.back().shoes[0].wrench_front - truth.shoes[0].wrench_front).squaredNorm();
  }
  for (const auto& f : frames)
    for (std::size_t k = 0; k < n_imu; ++k) gyro2 += (f.imus[k].omega_S - gyro_mean[k]).squaredNorm();
  const double per_axis = 3.0 * kSamples * n_imu;
  EXPECT_NEAR(std::sqrt(angle2 / (kSamples * n_imu)), std::sqrt(3.0) * 0.01, 0.001);  // |n|, n ~ N(0, s^2 I3)
  EXPECT_NEAR(std::sqrt(gyro2 / per_axis), 0.02, 0.001);
  EXPECT_NEAR(std::sqrt(acc2 / per_axis), 0.1, 0.005);
  EXPECT_NEAR(std::sqrt(wrench2 / (6.0 * kSamples)), 2.0, 0.1);
  // The bias: the mean over 2000 samples (its own error 0.02/sqrt(2000) = 4.5e-4 per axis)
  // is of the bias' size, and differs from sensor to sensor.
  double bias2 = 0.0;
  for (const auto& b : gyro_mean) bias2 += b.squaredNorm();
  EXPECT_NEAR(std::sqrt(bias2 / (3.0 * n_imu)), 0.05, 0.02);
  EXPECT_GT((gyro_mean[0] - gyro_mean[1]).norm(), 0.01);
  // The same seed gives the same samples.
  SuitMeasurement<Human> again(imu_frames<Human>(), default_shoe_channels(), noise);
  const RecordingFrame first = again.measure(0.0, q, Velocity::Zero(), Velocity::Zero(), standing_wrench(), Vector6d::Zero());
  EXPECT_EQ(first.imus[3].omega_S, frames[0].imus[3].omega_S);
  EXPECT_EQ(first.shoes[1].wrench_rear, frames[0].shoes[1].wrench_rear);
}

TEST(SuitMeasurement, UnknownFramesAreReportedByName) {
  try {
    SuitMeasurement<Human> suit({"pelvis_imu", "tail_imu"}, default_shoe_channels());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "suit measurement: sensor frame 'tail_imu' is not a frame of the model 'human'");
  }
}

}  // namespace
