#pragma once
// The person's part of the controller's inputs, checked each cycle before the tick:
//   valid    every value finite and each shoe's normal force within [-max_shoe_force,
//            max_shoe_force] (more than a few body weights is a sensor fault, not a
//            person); an invalid sample is replaced by the last valid one, so that the
//            tick runs on it while the supervisor reacts;
//   loaded   the person's hands carry at least `release_load_fraction` of the box's weight:
//            what the shoes carry beyond the person's weight and the rate of their
//            momentum, f_z,feet − m g − L̇_z (paper's model, Section IV). A person who let
//            go stands on the shoes with their body weight alone.
// Allocation-free.
#include <cmath>

#include "ergolift/control/coupled_sizes.hpp"
#include "ergolift/control/io.hpp"
#include "ergolift/scenario/defaults.hpp"

namespace ergolift::safety {

struct PersonCheckParameters {
  double max_shoe_force = scenario::defaults::person_max_shoe_force[0];  // N per shoe
  // Of the box's weight; negative: the watch is off. Off by default: on the suit's estimates
  // over DDS (the four-process lift) the hands' load read below a quarter of the box's weight
  // 30 ms into the hold although the person held the box, and hold_alone cost the lift; in
  // the simulator's person (exact shoes and momentum) 0.25 detects both hands letting go in
  // 30 ms. To be calibrated against a real suit before it is turned on.
  double release_load_fraction = scenario::defaults::person_release_load_fraction[0];
};

template <class S>
class PersonCheck {
 public:
  using Inputs = control::ControllerInputs<S>;
  using Sizes = control::CoupledSizes<S>;
  using Human = typename S::Human;
  using Object = typename S::Object;

  explicit PersonCheck(const PersonCheckParameters& p = {}) noexcept : p_(p) {}

  struct Result {
    bool valid = true;
    bool loaded = true;
    double hands_load = 0.0;  // N, downward on the person's hands
  };

  // Checks `in`'s person; an invalid one is replaced by the last valid sample.
  Result apply(Inputs& in) noexcept {
    Result r;
    r.valid = valid(in);
    if (r.valid) {
      last_valid_.q_human = in.q_human;
      last_valid_.nu_human = in.nu_human;
      last_valid_.shoe_wrenches = in.shoe_wrenches;
      last_valid_.human_momentum_rate = in.human_momentum_rate;
      last_valid_.human_timestamp = in.human_timestamp;
      has_valid_ = true;
    } else if (has_valid_) {
      in.q_human = last_valid_.q_human;
      in.nu_human = last_valid_.nu_human;
      in.shoe_wrenches = last_valid_.shoe_wrenches;
      in.human_momentum_rate = last_valid_.human_momentum_rate;
      in.human_timestamp = last_valid_.human_timestamp;
    }
    if (p_.release_load_fraction < 0.0) return r;  // the release watch is off: loaded
    r.hands_load = hands_load(in);
    const double g = -Human::gravity[2];
    // Shoes reading no weight at all are shoes without data (a person does not float): the
    // hands' load is then unknown, and taken as carried.
    double shoes_fz = 0.0;
    for (int k = 0; 6 * k + 2 < in.shoe_wrenches.size(); ++k) shoes_fz += std::abs(in.shoe_wrenches(6 * k + 2));
    r.loaded = shoes_fz < 0.1 * Human::total_mass * g ||
               r.hands_load >= p_.release_load_fraction * Object::total_mass * g;
    return r;
  }

  static double hands_load(const Inputs& in) noexcept {
    double fz = 0.0;
    // The shoes' wrenches fill the vector from its start (the entries past the feet are zero).
    for (int k = 0; 6 * k + 2 < in.shoe_wrenches.size(); ++k) fz += in.shoe_wrenches(6 * k + 2);
    const double g = -Human::gravity[2];
    return fz - Human::total_mass * g - in.human_momentum_rate(2);
  }

 private:
  bool valid(const Inputs& in) const noexcept {
    if (!(in.q_human.p_IB.allFinite() && in.q_human.R_IB.allFinite() && in.q_human.s.allFinite() &&
          in.nu_human.allFinite() && in.shoe_wrenches.allFinite() && in.human_momentum_rate.allFinite() &&
          std::isfinite(in.human_timestamp)))
      return false;
    for (int k = 0; 6 * k + 2 < in.shoe_wrenches.size(); ++k)
      if (std::abs(in.shoe_wrenches(6 * k + 2)) > p_.max_shoe_force) return false;
    return true;
  }

  PersonCheckParameters p_;
  Inputs last_valid_{};
  bool has_valid_ = false;
};

}  // namespace ergolift::safety
