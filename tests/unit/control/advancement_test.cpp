// Trajectory advancement: the paper's piecewise-linear joint reference and its right
// derivative, and psi following a hand that goes up and down.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ergolift/control/trajectory_advancement.hpp"

namespace {

using Advancement = ergolift::control::TrajectoryAdvancement<3, 8, 3>;
using Joints = Advancement::Joints;

Advancement three_postures(double gain = 3000.0, double max_step = 0.5) {
  std::array<Joints, 8> postures;  // Eigen's vectors start uninitialised: all zero first
  postures.fill(Joints::Zero());
  postures[1] = Joints(1.0, -0.5, 0.2);
  postures[2] = Joints(1.5, -1.5, 0.2);
  Advancement a;
  EXPECT_TRUE(a.configure(postures, 3, gain, max_step));
  return a;
}

TEST(TrajectoryAdvancement, PiecewiseLinearReferenceAndRightDerivative) {
  const Advancement a = three_postures();
  EXPECT_TRUE(a.desired(0.0).isApprox(Joints(0, 0, 0)));
  EXPECT_TRUE(a.desired(0.5).isApprox(Joints(0.5, -0.25, 0.1)));
  EXPECT_TRUE(a.desired(1.0).isApprox(Joints(1.0, -0.5, 0.2)));
  EXPECT_TRUE(a.desired(1.5).isApprox(Joints(1.25, -1.0, 0.2)));
  EXPECT_TRUE(a.desired(2.0).isApprox(Joints(1.5, -1.5, 0.2)));
  // Right derivative: at a knot, the next segment's slope; at the end, the last one's.
  EXPECT_TRUE(a.delta(0.99).isApprox(Joints(1.0, -0.5, 0.2)));
  EXPECT_TRUE(a.delta(1.0).isApprox(Joints(0.5, -1.0, 0.0)));
  EXPECT_TRUE(a.delta(2.0).isApprox(Joints(0.5, -1.0, 0.0)));
  EXPECT_DOUBLE_EQ(a.psi_max(), 2.0);
}

TEST(TrajectoryAdvancement, RejectsBadConfiguration) {
  Advancement a;
  std::array<Joints, 8> postures{};
  EXPECT_FALSE(a.configure(postures, 0, 1.0, 0.5));
  EXPECT_FALSE(a.configure(postures, 9, 1.0, 0.5));
  EXPECT_FALSE(a.configure(postures, 2, -1.0, 0.5));
  EXPECT_FALSE(a.configure(postures, 2, 1.0, 0.0));
}

// A robot whose hand is p = J_s s and follows s_des exactly; the person's hand goes up to
// the height of the last posture's hand, beyond it, then back down below the first.
TEST(TrajectoryAdvancement, PsiFollowsTheHandUpAndDownWithinRange) {
  Advancement a = three_postures(20.0, 0.5);
  Eigen::Matrix3d J_s;
  J_s << 0.1, 0.0, 0.0, 0.0, 0.1, 0.0, 0.2, -0.1, 0.3;  // hand height mostly from joint 0
  const double dt = 0.001;
  double psi_max_seen = 0.0, psi_prev = 0.0;
  bool went_up = false, went_down = false;
  const Eigen::Vector3d top = J_s * a.desired(2.0);
  for (int k = 0; k < 12000; ++k) {
    const double t = k * dt;
    // 0-5 s: up to 1.2 × the top; 5-12 s: down to below the bottom.
    const double w = t < 5.0 ? 1.2 * t / 5.0 : 1.2 - 1.4 * (t - 5.0) / 7.0;
    const double w_dot = t < 5.0 ? 1.2 / 5.0 : -1.4 / 7.0;
    const Eigen::Vector3d p = J_s * a.desired(a.psi());
    a.step(J_s * a.delta(a.psi()), p, w * top, w_dot * top, dt);
    EXPECT_GE(a.psi(), 0.0);
    EXPECT_LE(a.psi(), 2.0);
    if (t < 5.0 && a.psi() > psi_prev + 1e-12) went_up = true;
    if (t > 6.0 && a.psi() < psi_prev - 1e-12) went_down = true;
    psi_max_seen = std::max(psi_max_seen, a.psi());
    psi_prev = a.psi();
    // While the target lies between the postures' hands, psi is where the robot's hand
    // comes closest to it along the path, up to the lag of a gain-20 tracker at the knot.
    if (t > 1.0 && t < 4.0 && k % 100 == 0) {
      double best = 0.0, best_d = 1e9;
      for (double s = 0.0; s <= 2.0; s += 1e-3) {
        const double d = (J_s * a.desired(s) - w * top).norm();
        if (d < best_d) best_d = d, best = s;
      }
      EXPECT_NEAR(a.psi(), best, 0.1) << t;
    }
  }
  EXPECT_TRUE(went_up);
  EXPECT_TRUE(went_down);
  EXPECT_DOUBLE_EQ(psi_max_seen, 2.0);  // clamped at the top
  EXPECT_DOUBLE_EQ(a.psi(), 0.0);       // and at the bottom
}

TEST(TrajectoryAdvancement, StepIsClamped) {
  Advancement a = three_postures(1e9, 0.5);
  const Eigen::Matrix3d J_s = Eigen::Matrix3d::Identity();
  a.step(J_s * a.delta(a.psi()), Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 0, 0),
         Eigen::Vector3d::Zero(), 0.001);
  EXPECT_DOUBLE_EQ(a.psi(), 0.5);
  EXPECT_DOUBLE_EQ(a.psi_dot(), 500.0);
}

// With the joints' speed limits, psi follows a hand that outruns them only as fast as the
// slowest joint of each segment allows: no reference joint speed beyond its limit, psi
// still at the top in the end, and a segment that moves a joint ten times less followed
// ten times faster.
TEST(TrajectoryAdvancement, TheReferencesKeepEveryJointWithinItsSpeedLimit) {
  Advancement a = three_postures(3000.0, 0.5);
  const Joints v_max(0.5, 2.0, 1.0);
  ASSERT_TRUE(a.limit_joint_speeds(v_max));
  EXPECT_FALSE(a.limit_joint_speeds(Joints(0.5, 0.0, 1.0)));
  EXPECT_DOUBLE_EQ(a.rate_max(0), 0.5);  // joint 0: 1 rad on segment 0
  EXPECT_DOUBLE_EQ(a.rate_max(1), 1.0);  // joint 0 (0.5 rad at 0.5/s) and 1 (1 rad at 2/s)
  const Eigen::Matrix3d J_s = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d top = a.desired(2.0);
  const double dt = 0.001;
  double worst = 0.0;
  for (int k = 0; k < 6000; ++k) {
    // The hand jumps to the top at once: unlimited, psi would be there in one tick.
    const Eigen::Vector3d p = J_s * a.desired(a.psi());
    a.step(J_s * a.delta(a.psi()), p, top, Eigen::Vector3d::Zero(), dt);
    const Joints rate = a.desired_rate();
    for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(rate(j)) / v_max(j));
    if (k == 999) {
      EXPECT_NEAR(a.psi(), 0.5, 1e-9);  // 1 s at 0.5/s on segment 0
    }
  }
  EXPECT_LE(worst, 1.0 + 1e-9);
  EXPECT_GT(worst, 0.99);  // and it does use the limit
  EXPECT_DOUBLE_EQ(a.psi(), 2.0);  // 2 s on segment 0, 1 s on segment 1
}

// The paper's K_track = 3000 at 1 kHz: an explicit Euler step would multiply the error by
// 1 - K dt = -2 every tick. The step decays it by exp(-K dt) instead: psi approaches a still
// target from below, never overshoots, and is there to 1e-9 within ten ticks.
TEST(TrajectoryAdvancement, ThePapersGainAtOneKilohertzConvergesWithoutOvershoot) {
  Advancement a = three_postures(3000.0, 0.5);
  Eigen::Matrix3d J_s;
  J_s << 0.1, 0.0, 0.0, 0.0, 0.1, 0.0, 0.2, -0.1, 0.3;
  const Eigen::Vector3d target = J_s * a.desired(0.7);
  double previous = a.psi();
  for (int k = 0; k < 10; ++k) {
    a.step(J_s * a.delta(a.psi()), J_s * a.desired(a.psi()), target, Eigen::Vector3d::Zero(),
           0.001);
    EXPECT_GE(a.psi(), previous) << k;
    EXPECT_LE(a.psi(), 0.7 + 1e-12) << k;
    previous = a.psi();
  }
  EXPECT_NEAR(a.psi(), 0.7, 1e-9);
}

}  // namespace

namespace {

// Held (the supervisor's hold), psi stays where it is and its rate and the reference's rate
// are zero while the hand moves away; released, psi follows again.
TEST(TrajectoryAdvancement, HeldPsiStaysWhileTheHandMovesAndFollowsOnceReleased) {
  Advancement a = three_postures(20.0, 0.5);
  const Eigen::Matrix3d J_s = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d target = J_s * a.desired(1.5);
  for (int k = 0; k < 2000; ++k) a.step(J_s * a.delta(a.psi()), J_s * a.desired(a.psi()), target, Eigen::Vector3d::Zero(), 0.001);
  const double psi = a.psi();
  EXPECT_GT(psi, 1.0);
  for (int k = 0; k < 1000; ++k) {
    a.hold();
    EXPECT_EQ(a.psi(), psi);
    EXPECT_EQ(a.psi_dot(), 0.0);
    EXPECT_TRUE(a.desired_rate().isZero());
  }
  const Eigen::Vector3d low = J_s * a.desired(0.5);
  for (int k = 0; k < 2000; ++k) a.step(J_s * a.delta(a.psi()), J_s * a.desired(a.psi()), low, Eigen::Vector3d::Zero(), 0.001);
  EXPECT_NEAR(a.psi(), 0.5, 0.05);
}

// The controlled lowering: from psi at rest, psi goes down to 0 in the time its share of the
// range takes (full range 4 s: from 1.5 of 2, 3 s), monotonically, ending at rest, with its
// third difference (jerk) bounded by the quintic's 60 |d| / T^3.
TEST(TrajectoryAdvancement, LowersAlongAMinimumJerkPathToTheLowestPosture) {
  Advancement a = three_postures();
  a.reset(1.5);
  const double dt = 0.001, T = 3.0;
  std::vector<double> psi{a.psi()};
  while (!a.lowered()) {
    a.lower(4.0, dt);
    psi.push_back(a.psi());
    ASSERT_LE(psi.back(), psi[psi.size() - 2] + 1e-12) << "not monotone at " << psi.size();
    ASSERT_LT(psi.size(), 5000u);
  }
  EXPECT_NEAR((psi.size() - 1) * dt, T, 1e-9);
  EXPECT_EQ(a.psi(), 0.0);
  EXPECT_NEAR(a.psi_dot(), 0.0, 1e-6);
  double peak_rate = 0.0, jerk_max = 0.0;
  for (std::size_t k = 1; k < psi.size(); ++k) peak_rate = std::max(peak_rate, (psi[k - 1] - psi[k]) / dt);
  for (std::size_t k = 3; k < psi.size(); ++k)
    jerk_max = std::max(jerk_max, std::abs(psi[k] - 3 * psi[k - 1] + 3 * psi[k - 2] - psi[k - 3]) / (dt * dt * dt));
  EXPECT_NEAR(peak_rate, 1.875 * 1.5 / T, 1e-3);
  EXPECT_LE(jerk_max, 60.0 * 1.5 / (T * T * T) * 1.01);
  // It stays down; a reset ends the lowering.
  a.lower(4.0, dt);
  EXPECT_EQ(a.psi(), 0.0);
  a.reset(1.0);
  EXPECT_FALSE(a.lowering());
}

}  // namespace
