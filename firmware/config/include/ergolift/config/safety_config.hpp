#pragma once
// The robot computer's safety parameters from a parameter set (the scenario's `parameters:`
// or ergolift-rt's parameters file), each checked: a tick count is a whole number from 1 to
// 10⁶, a tolerance positive, the rate limit zero (none) or positive. Throws InputError naming
// the key and its value.
#include <cmath>
#include <sstream>
#include <string>

#include "ergolift/config/controller_config.hpp"
#include "ergolift/input_error.hpp"
#include "ergolift/safety/safety_parameters.hpp"
#include "ergolift/scenario/parameters.hpp"

namespace ergolift::config {

namespace detail {

inline std::string number_text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

inline int safety_ticks(const scenario::ParameterSet& set, const std::string& where, const std::string& key) {
  const double v = scalar(set, where, key);
  if (!(v >= 1.0 && v <= 1e6) || v != std::floor(v))
    throw InputError(where + key + ": expected a whole number of ticks from 1 to 1000000, got " + number_text(v));
  return static_cast<int>(v);
}

inline double positive(const scenario::ParameterSet& set, const std::string& where, const std::string& key) {
  const double v = scalar(set, where, key);
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(where + key + ": must be positive, got " + number_text(v));
  return v;
}

}  // namespace detail

// `where` prefixes the keys in errors ("<file>: parameters." or "<file>: ").
inline safety::SafetyParameters safety_parameters(const scenario::ParameterSet& set, const std::string& where) {
  using detail::positive;
  using detail::safety_ticks;
  safety::SafetyParameters p;
  safety::SupervisorParameters& s = p.supervisor;
  s.hold_ticks = safety_ticks(set, where, "supervisor_hold_ticks");
  s.feedback_lost_ticks = safety_ticks(set, where, "supervisor_feedback_lost_ticks");
  s.person_stale_ticks = safety_ticks(set, where, "supervisor_person_stale_ticks");
  s.qp_failure_ticks = safety_ticks(set, where, "supervisor_qp_failure_ticks");
  s.clamp_ticks = safety_ticks(set, where, "supervisor_clamp_ticks");
  s.overrun_ticks = safety_ticks(set, where, "supervisor_overrun_ticks");
  s.person_invalid_ticks = safety_ticks(set, where, "supervisor_person_invalid_ticks");
  s.encoder_ticks = safety_ticks(set, where, "supervisor_encoder_ticks");
  s.release_ticks = safety_ticks(set, where, "supervisor_release_ticks");
  s.references_ticks = safety_ticks(set, where, "supervisor_references_ticks");
  s.box_tilt_ticks = safety_ticks(set, where, "supervisor_box_tilt_ticks");
  s.recover_ticks = safety_ticks(set, where, "supervisor_recover_ticks");
  s.safe_hold_ticks = safety_ticks(set, where, "supervisor_safe_hold_ticks");
  s.fault_lower_ticks = safety_ticks(set, where, "supervisor_fault_lower_ticks");
  p.person.max_shoe_force = positive(set, where, "person_max_shoe_force");
  p.person.release_load_fraction = scalar(set, where, "person_release_load_fraction");
  if (!(p.person.release_load_fraction < 1.0))
    throw InputError(where + "person_release_load_fraction: must be below 1 (negative: off), got " +
                     detail::number_text(p.person.release_load_fraction));
  p.reference_tolerance = positive(set, where, "reference_tolerance");
  p.box_tilt_tolerance = positive(set, where, "box_tilt_tolerance");
  p.encoder_tolerance = positive(set, where, "encoder_tolerance");
  p.torque_rate_limit = scalar(set, where, "torque_rate_limit");
  if (!(p.torque_rate_limit >= 0.0) || !std::isfinite(p.torque_rate_limit))
    throw InputError(where + "torque_rate_limit: must be zero (no limit) or positive, got " +
                     detail::number_text(p.torque_rate_limit));
  return p;
}

}  // namespace ergolift::config
