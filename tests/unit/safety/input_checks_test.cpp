// The checks of the tick's inputs on the paper's robot and person: an encoder spike the
// velocity cannot explain is replaced by the prediction, a motion it explains is kept; a
// person's sample with NaN or an impossible shoe force is replaced by the last valid one; the
// hands' load is what the shoes carry beyond the person's weight and momentum rate; nothing
// is allocated.
#include <gtest/gtest.h>

#include <limits>

#include "ergolift/gen/paper/controller.hpp"
#include "ergolift/safety/encoder_check.hpp"
#include "ergolift/safety/person_check.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using S = ergolift::gen::paper::Scenario;
using ergolift::safety::EncoderCheck;
using ergolift::safety::PersonCheck;
using ergolift::safety::PersonCheckParameters;
constexpr int nj = S::Robot::n_joints;
using Joints = EncoderCheck<nj>::Joints;

TEST(EncoderCheck, ReplacesASpikeByThePredictionAndKeepsMotionTheVelocityExplains) {
  EncoderCheck<nj> check(0.02);
  Joints s = Joints::Zero(), v = Joints::Constant(1.0);  // 1 rad/s
  EXPECT_EQ(check.apply(s, v, 1e-3), 0);                // the first reading has nothing to compare
  for (int k = 1; k <= 100; ++k) {
    Joints r = Joints::Constant(k * 1e-3);
    ASSERT_EQ(check.apply(r, v, 1e-3), 0) << k;
  }
  Joints spike = Joints::Constant(0.101);
  spike(3) += 0.1;
  EXPECT_EQ(check.apply(spike, v, 1e-3), 1);
  EXPECT_NEAR(spike(3), 0.101, 1e-12);  // the prediction
  EXPECT_DOUBLE_EQ(spike(0), 0.101);
  Joints nan = Joints::Constant(0.102);
  nan(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(check.apply(nan, v, 1e-3), 1);
  EXPECT_NEAR(nan(0), 0.102, 1e-12);
  EXPECT_EQ(check.replaced(), 2u);
}

ergolift::control::ControllerInputs<S> standing(double hands_load) {
  ergolift::control::ControllerInputs<S> in;
  const double weight = S::Human::total_mass * 9.81 + hands_load;
  in.shoe_wrenches(2) = 0.5 * weight;
  in.shoe_wrenches(8) = 0.5 * weight;
  return in;
}

TEST(PersonCheck, AnInvalidSampleIsReplacedByTheLastValidOne) {
  PersonCheck<S> check;
  auto in = standing(20.0);
  in.q_human.s(0) = 0.3;
  EXPECT_TRUE(check.apply(in).valid);
  auto bad = standing(20.0);
  bad.q_human.s(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(check.apply(bad).valid);
  EXPECT_DOUBLE_EQ(bad.q_human.s(0), 0.3);
  auto heavy = standing(20.0);
  heavy.shoe_wrenches(2) = 1e6;
  heavy.q_human.s(0) = 0.7;
  EXPECT_FALSE(check.apply(heavy).valid);
  EXPECT_DOUBLE_EQ(heavy.shoe_wrenches(2), in.shoe_wrenches(2));
  EXPECT_DOUBLE_EQ(heavy.q_human.s(0), 0.3);
}

TEST(PersonCheck, TheHandsLoadIsWhatTheShoesCarryBeyondTheWeightAndTheReleaseWatchIsOffByDefault) {
  PersonCheckParameters p;
  EXPECT_LT(p.release_load_fraction, 0.0);
  auto released = standing(0.0);
  EXPECT_TRUE(PersonCheck<S>(p).apply(released).loaded);  // off: always loaded
  p.release_load_fraction = 0.25;
  PersonCheck<S> check(p);
  const double quarter = 0.25 * S::Object::total_mass * 9.81;
  auto holding = standing(quarter + 1.0);
  const auto r = check.apply(holding);
  EXPECT_NEAR(r.hands_load, quarter + 1.0, 1e-9);
  EXPECT_TRUE(r.loaded);
  auto let_go = standing(quarter - 1.0);
  EXPECT_FALSE(check.apply(let_go).loaded);
  auto accelerating_up = standing(quarter + 1.0);
  accelerating_up.human_momentum_rate(2) = 2.0;  // 2 N of the shoes' excess moves the person
  EXPECT_FALSE(check.apply(accelerating_up).loaded);
  ergolift::control::ControllerInputs<S> no_shoes;  // no shoe data: unknown, taken as carried
  EXPECT_TRUE(check.apply(no_shoes).loaded);
}

TEST(PersonCheck, ChecksWithoutAllocating) {
  PersonCheckParameters p;
  p.release_load_fraction = 0.25;
  auto check = std::make_unique<PersonCheck<S>>(p);
  auto in = std::make_unique<ergolift::control::ControllerInputs<S>>(standing(20.0));
  EncoderCheck<nj> encoders;
  Joints s = Joints::Zero(), v = Joints::Zero();
  ergolift::test::HeapCounter counter;
  for (int k = 0; k < 10000; ++k) {
    in->q_human.s(0) = k % 100 == 0 ? std::numeric_limits<double>::quiet_NaN() : 0.1;
    (void)check->apply(*in);
    s(0) = k % 500 == 0 ? 1.0 : 0.0;
    (void)encoders.apply(s, v, 1e-3);
  }
  EXPECT_EQ(counter.allocations(), 0u);
}

}  // namespace
