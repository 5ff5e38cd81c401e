#pragma once
// The sensor model of the closed loop (closed_loop.hpp): the controller's inputs as the
// robot computer's sensors would give them, read from the world (the robot's and the box's
// poses and velocities) and from the person's driver (person_driver.hpp: their state, the
// wrenches their force shoes measure, their momentum rate). Only the shoes are noisy: white
// Gaussian noise of SimOptions' standard deviations, from one seeded generator, so that a
// run is repeatable.
#include <random>

#include <Eigen/Core>

#include "ergolift/sim/person_driver.hpp"
#include "ergolift/sim/simulation.hpp"
#include "ergolift/sim/world.hpp"

namespace ergolift::sim {

template <class S>
class SensorModel {
 public:
  explicit SensorModel(const SimOptions& opt)
      : rng_(opt.seed), shoe_force_noise_(opt.shoe_force_noise), shoe_moment_noise_(opt.shoe_moment_noise) {}

  void read(const World& world, const typename PersonDriver<S>::Tick& person, double t,
            control::ControllerInputs<S>& in) {
    in.time = t;
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
    Eigen::VectorXd s, nu;
    world.robot_state(p, R, s, nu);
    in.q_robot.p_IB = p;
    in.q_robot.R_IB = R;
    in.q_robot.s = s;
    in.nu_robot = nu;
    world.object_state(p, R, nu);
    in.q_object.p_IB = p;
    in.q_object.R_IB = R;
    in.nu_object = nu;
    in.q_human = person.state.q;
    in.nu_human = person.state.nu;
    in.human_timestamp = t;
    // Every component draws its sample, whatever its deviation, to keep the sequence.
    for (int i = 0; i < person.w_feet.size(); ++i)
      in.shoe_wrenches(i) =
          person.w_feet(i) + gauss_(rng_) * ((i % 6) < 3 ? shoe_force_noise_ : shoe_moment_noise_);
    in.human_momentum_rate = person.momentum_rate;
  }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double shoe_force_noise_, shoe_moment_noise_;
};

}  // namespace ergolift::sim
