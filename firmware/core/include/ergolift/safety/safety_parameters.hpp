#pragma once
// Every number of the robot computer's safety layer in one place: the supervisor's ticks,
// the checks of the person's data, of the references and of the encoders, the torques' rate
// limit. The scenario's `parameters:` (and ergolift-rt's parameters file) override them
// (config/safety_config.hpp); the defaults are scenario/defaults.hpp's.
#include "ergolift/safety/person_check.hpp"
#include "ergolift/safety/supervisor.hpp"
#include "ergolift/scenario/defaults.hpp"

namespace ergolift::safety {

struct SafetyParameters {
  SupervisorParameters supervisor;
  PersonCheckParameters person;
  double encoder_tolerance = scenario::defaults::encoder_tolerance[0];   // rad
  double reference_tolerance = scenario::defaults::reference_tolerance[0];  // m
  double box_tilt_tolerance = scenario::defaults::box_tilt_tolerance[0];    // rad
  double torque_rate_limit = scenario::defaults::torque_rate_limit[0];  // effort limits per s
};

}  // namespace ergolift::safety
