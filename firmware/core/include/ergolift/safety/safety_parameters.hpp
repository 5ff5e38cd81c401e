#pragma once
// Every number of the robot computer's safety layer in one place: the supervisor's ticks,
// the checks of the person's data and of the encoders. The scenario's `safety:` section
// overrides them (config/safety_parameters.hpp); these are the defaults.
#include "ergolift/safety/person_check.hpp"
#include "ergolift/safety/supervisor.hpp"

namespace ergolift::safety {

struct SafetyParameters {
  SupervisorParameters supervisor;
  PersonCheckParameters person;
  double encoder_tolerance = 0.02;  // rad beyond the velocities' integral over one cycle
};

}  // namespace ergolift::safety
