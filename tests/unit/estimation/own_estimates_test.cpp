// OwnEstimates: the person's state in the suit's frame lands in the world frame at the same
// place wherever the suit's origin is (the grasp registers it); between samples the person
// is carried forward along their velocity for the sample's age, and a new sample that
// disagrees is followed over the time constant, not in one step; the base starts at the
// localized start and the box at its start pose.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <Eigen/Geometry>

#include "ergolift/estimation/own_estimates.hpp"
#include "ergolift/gen/paper/scenario.hpp"

namespace {

using namespace ergolift;
using S = gen::paper::Scenario;
using Inputs = control::ControllerInputs<S>;

std::unique_ptr<Inputs> scene() {
  auto in = std::make_unique<Inputs>();
  for (int j = 0; j < S::Robot::n_joints; ++j) in->q_robot.s(j) = 0.2 * std::sin(0.9 * j);
  for (int j = 0; j < S::Human::n_joints; ++j) in->q_human.s(j) = 0.2 * std::cos(0.7 * j);
  in->q_robot.p_IB = {-0.5, 0.0, 0.6};
  in->q_human.p_IB = {0.5, 0.0, 0.9};
  in->q_human.R_IB = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  in->q_object.p_IB = {0.0, 0.02, 0.55};
  return in;
}

TEST(OwnEstimates, ThePersonLandsInTheWorldWhereverTheSuitsOriginIs) {
  auto world = std::make_unique<estimation::OwnEstimates<S>>();
  auto shifted = std::make_unique<estimation::OwnEstimates<S>>();
  auto a = scene(), b = scene();
  const Eigen::Vector3d suit_origin(1.7, -0.4, 0.05);
  b->q_human.p_IB -= suit_origin;  // the same person in a suit frame whose origin is elsewhere
  world->reset(*a, a->q_robot.R_IB, 0.5);
  shifted->reset(*b, b->q_robot.R_IB, 0.5);
  EXPECT_LT((shifted->suit_origin() - world->suit_origin() - suit_origin).norm(), 1e-12);
  world->update(a->q_robot.R_IB, Eigen::Vector3d::Zero(), {300.0, 300.0}, 0.0, *a);
  shifted->update(b->q_robot.R_IB, Eigen::Vector3d::Zero(), {300.0, 300.0}, 0.0, *b);
  EXPECT_LT((a->q_human.p_IB - b->q_human.p_IB).norm(), 1e-12);
  EXPECT_LT((a->q_object.p_IB - b->q_object.p_IB).norm(), 1e-12);
  // Standing still at the start: the base is the localized one, the box its start pose.
  EXPECT_LT((a->q_robot.p_IB - Eigen::Vector3d(-0.5, 0.0, 0.6)).norm(), 1e-12);
  EXPECT_LT((world->box().position() - Eigen::Vector3d(0.0, 0.02, 0.55)).norm(), 1e-9);
}

TEST(OwnEstimates, CarriesThePersonForwardAlongTheirVelocityForTheSamplesAge) {
  auto estimates = std::make_unique<estimation::OwnEstimates<S>>();
  auto start = scene();
  estimates->reset(*start, start->q_robot.R_IB, 0.5);
  auto in = scene();
  in->nu_human.setZero();
  in->nu_human.head<3>() = Eigen::Vector3d(0.2, -0.1, 0.05);
  in->nu_human.segment<3>(3) = Eigen::Vector3d(0.0, 0.0, 0.5);
  in->nu_human.tail<S::Human::n_joints>().setConstant(0.3);
  const auto sample = scene();
  const double age = 0.008;
  estimates->update(in->q_robot.R_IB, Eigen::Vector3d::Zero(), {300.0, 300.0}, age, *in);
  const Eigen::Vector3d expected = sample->q_human.p_IB + age * Eigen::Vector3d(0.2, -0.1, 0.05) + estimates->suit_origin();
  EXPECT_LT((in->q_human.p_IB - expected).norm(), 1e-12);
  EXPECT_NEAR(in->q_human.s(3), sample->q_human.s(3) + age * 0.3, 1e-12);
  const Eigen::Matrix3d R_expected = Eigen::AngleAxisd(age * 0.5, Eigen::Vector3d::UnitZ()) * sample->q_human.R_IB;
  EXPECT_LT((in->q_human.R_IB - R_expected).norm(), 1e-12);
}

TEST(OwnEstimates, FollowsANewSampleOverTheTimeConstantNotInOneStep) {
  constexpr double period = 1e-3, tau = 0.02;
  auto estimates = std::make_unique<estimation::OwnEstimates<S>>();
  auto start = scene();
  estimates->reset(*start, start->q_robot.R_IB, 0.5, period, tau);
  auto in = scene();
  estimates->update(in->q_robot.R_IB, Eigen::Vector3d::Zero(), {300.0, 300.0}, 0.0, *in);
  const Eigen::Vector3d p0 = in->q_human.p_IB;
  const double s0 = in->q_human.s(3);
  // A sample 1 cm and 0.01 rad away from where the person was, the person at rest.
  double distance = 0.01;
  for (int k = 1; k <= 100; ++k) {
    auto sample = scene();
    sample->q_human.p_IB.x() += 0.01;
    sample->q_human.s(3) += 0.01;
    estimates->update(sample->q_robot.R_IB, Eigen::Vector3d::Zero(), {300.0, 300.0}, 0.0, *sample);
    const double remaining = 0.01 - (sample->q_human.p_IB.x() - p0.x());
    EXPECT_NEAR(remaining, 0.01 * std::pow(1.0 - period / tau, k), 1e-12) << k;
    EXPECT_LT(remaining, distance) << k;  // always closer, never past it
    EXPECT_GT(remaining, 0.0) << k;
    EXPECT_NEAR(sample->q_human.s(3) - s0, 0.01 - remaining, 1e-12) << k;
    distance = remaining;
  }
  EXPECT_LT(distance, 0.01 * 0.01);  // five time constants: within 1 %
}

}  // namespace
