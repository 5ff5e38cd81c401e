#pragma once
// The robot computer's supervisor: a state machine over the facts of each cycle (the
// drives, the person's data, the tick's outcome, the clock), a pure function of those facts
// and its own counters. Each transition carries its cause. Allocation-free; no I/O: the loop
// reports the transitions after the run.
//
//   init ──drives commanded──▶ enabling ──enabled, inputs ready, controller active──▶ hold
//   hold ──hold_ticks in hold without a fault engaging──▶ collaborate
//   hold | collaborate ──a watched fault persists──▶ safe_hold ──recover_ticks clear──▶ hold
//   hold | collaborate | safe_hold ──the person's hands unloaded, or the box tilting──▶ hold_alone
//   hold_alone ──the person's hands loaded again, recover_ticks clear──▶ hold
//   any ──a drive lost──▶ fault (latched) ──fault_lower_ticks──▶ controlled_lower
//   safe_hold ──safe_hold_ticks without recovering──▶ controlled_lower (final)
//
// No state cuts the torques: a humanoid holding a box falls, and the box with it. Outside
// collaborate the references are held (psi frozen: the robot keeps its posture with the
// box); in hold_alone the person's grasps also leave the problem (the robot holds the box
// alone); in fault the controller goes on with every drive that still answers, the
// references held, and nothing returns to collaboration; in controlled_lower the references
// go down to the lowest reference posture along a minimum-jerk path, the box's pose
// following the robot's hands, and the robot stands there holding it (no state ever cuts
// the torques: a standing humanoid is not statically stable without them).
//
// The watched faults, each with the ticks it must persist: fresh feedback missing from the
// drives (feedback_lost_ticks), the person's data stale (person_stale_ticks) or invalid
// (person_invalid_ticks), the tick not ok (qp_failure_ticks), a torque clamped to its limit
// (clamp_ticks), an overrun (overrun_ticks), an encoder reading its velocity cannot explain
// (encoder_ticks), the references away from the box the robot holds (references_ticks); an
// output that is not finite at once. The person letting go, watched by the box tilting
// beyond its tolerance (box_tilt_ticks) or their hands carrying none of the box
// (release_ticks), engages hold_alone instead. controlled_lower is final: a drive lost in
// it changes nothing the robot does, which is already lowering the box.
#include <array>
#include <cstdint>

#include "ergolift/safety/realtime_scope.hpp"
#include "ergolift/scenario/defaults.hpp"

namespace ergolift::safety {

enum class SupervisorState : std::uint8_t {
  init = 0,
  enabling,
  hold,
  collaborate,
  safe_hold,
  hold_alone,
  fault,
  controlled_lower,
};
enum class SupervisorCause : std::uint8_t {
  none = 0,
  drives_commanded,
  started,             // drives enabled, inputs ready, controller active
  hold_settled,
  recovered,
  drive_fault,
  feedback_lost,
  person_stale,
  tick_failures,
  torque_clamps,
  output_not_finite,
  overruns,
  person_invalid,
  encoder_implausible,
  person_released,
  person_loaded,
  references_jump,
  box_tilting,
  safe_hold_timeout,
  lowering_after_fault,
};

// What the loop knows at the end of one cycle.
struct CycleFacts {
  bool drives_commanded = false;   // the master is walking the drives to operation enabled
  bool drives_enabled = false;     // every drive enabled, with fresh feedback this cycle
  bool drive_fault = false;        // a drive in its fault state
  bool inputs_ready = false;       // the robot's sensors and the person's data are in
  bool controller_active = false;
  bool person_ok = true;           // the person's newest sample is fresh
  bool person_valid = true;        // and finite and within range
  bool person_loaded = true;       // the person's hands carry their part of the box
  bool tick_ok = true;             // the controller's tick (when active) was ok
  bool outputs_finite = true;
  int torques_clamped = 0;
  bool overrun = false;            // this cycle's work ended past the next deadline
  int encoders_implausible = 0;    // joints whose position jumped more than their velocity explains
  bool references_consistent = true;  // the box's pose from the person's hands is where the robot holds it
  bool box_level = true;           // the box within its tilt tolerance
};

// Ticks each fault must persist before it engages the reaction (1 ms ticks); the defaults
// are the scenario's (scenario/defaults.hpp, `supervisor_*`).
struct SupervisorParameters {
  // In hold, the box held and the references frozen, before collaborating: fixed, so that
  // the references are released while the person still stands (a late release would have
  // the references catch up with a person already lifting).
  int hold_ticks = ticks(scenario::defaults::supervisor_hold_ticks);
  int feedback_lost_ticks = ticks(scenario::defaults::supervisor_feedback_lost_ticks);
  int person_stale_ticks = ticks(scenario::defaults::supervisor_person_stale_ticks);
  int qp_failure_ticks = ticks(scenario::defaults::supervisor_qp_failure_ticks);
  int clamp_ticks = ticks(scenario::defaults::supervisor_clamp_ticks);
  int overrun_ticks = ticks(scenario::defaults::supervisor_overrun_ticks);
  int person_invalid_ticks = ticks(scenario::defaults::supervisor_person_invalid_ticks);
  int encoder_ticks = ticks(scenario::defaults::supervisor_encoder_ticks);
  int release_ticks = ticks(scenario::defaults::supervisor_release_ticks);
  int references_ticks = ticks(scenario::defaults::supervisor_references_ticks);
  int box_tilt_ticks = ticks(scenario::defaults::supervisor_box_tilt_ticks);
  int recover_ticks = ticks(scenario::defaults::supervisor_recover_ticks);
  int safe_hold_ticks = ticks(scenario::defaults::supervisor_safe_hold_ticks);
  int fault_lower_ticks = ticks(scenario::defaults::supervisor_fault_lower_ticks);

  static constexpr int ticks(const std::array<double, 1>& v) noexcept { return static_cast<int>(v[0]); }
};

struct Transition {
  bool changed = false;
  SupervisorState from = SupervisorState::init, to = SupervisorState::init;
  SupervisorCause cause = SupervisorCause::none;
};

class Supervisor {
 public:
  explicit Supervisor(const SupervisorParameters& p = {}) noexcept : p_(p) {}

  Transition step(const CycleFacts& f) noexcept ERGOLIFT_NONBLOCKING {
    const RealtimeScope realtime;
    count(f);
    const SupervisorState from = state_;
    SupervisorCause cause = SupervisorCause::none;
    if (state_ != SupervisorState::fault && state_ != SupervisorState::controlled_lower && f.drive_fault) {
      cause = SupervisorCause::drive_fault;
      state_ = SupervisorState::fault;
    } else {
      switch (state_) {
        case SupervisorState::init:
          if (f.drives_commanded) state_ = SupervisorState::enabling, cause = SupervisorCause::drives_commanded;
          break;
        case SupervisorState::enabling:
          if (f.drives_enabled && f.inputs_ready && f.controller_active)
            state_ = SupervisorState::hold, cause = SupervisorCause::started;
          break;
        case SupervisorState::hold:
        case SupervisorState::collaborate:
          cause = let_go();
          if (cause != SupervisorCause::none) {
            state_ = SupervisorState::hold_alone;
            break;
          }
          cause = watched_fault();
          if (cause != SupervisorCause::none) state_ = SupervisorState::safe_hold;
          else if (state_ == SupervisorState::hold && in_state_ + 1 >= p_.hold_ticks)
            state_ = SupervisorState::collaborate, cause = SupervisorCause::hold_settled;
          break;
        case SupervisorState::safe_hold:
          cause = let_go();
          if (cause != SupervisorCause::none) state_ = SupervisorState::hold_alone;
          else if (clear_ >= p_.recover_ticks) state_ = SupervisorState::hold, cause = SupervisorCause::recovered;
          else if (in_state_ + 1 >= p_.safe_hold_ticks)
            state_ = SupervisorState::controlled_lower, cause = SupervisorCause::safe_hold_timeout;
          break;
        case SupervisorState::hold_alone:
          if (loaded_ >= p_.recover_ticks && clear_ >= p_.recover_ticks)
            state_ = SupervisorState::hold, cause = SupervisorCause::person_loaded;
          break;
        case SupervisorState::fault:
          if (in_state_ + 1 >= p_.fault_lower_ticks)
            state_ = SupervisorState::controlled_lower, cause = SupervisorCause::lowering_after_fault;
          break;
        case SupervisorState::controlled_lower:
          break;
      }
    }
    collaborated_ = collaborated_ || state_ == SupervisorState::collaborate;
    Transition t;
    t.changed = state_ != from;
    t.from = from;
    t.to = state_;
    t.cause = cause;
    in_state_ = t.changed ? 0 : in_state_ + 1;
    return t;
  }

  [[nodiscard]] SupervisorState state() const noexcept { return state_; }
  // What the controller does in the current state.
  [[nodiscard]] bool references_held() const noexcept { return state_ != SupervisorState::collaborate; }
  [[nodiscard]] bool person_grasps_released() const noexcept { return state_ == SupervisorState::hold_alone; }
  // In hold, safe_hold and fault the references follow the robot's own hands rather than
  // stay frozen: a person still holding the box moves it, and a robot frozen against them
  // saturates its drives and falls (measured: the up-and-down motion, lowering, lost a foot
  // within 0.6 s of a 50 ms stop of the person's data with frozen references). In
  // hold_alone nobody else holds the box, and the references stay where they are; in the
  // first hold, before any collaboration, the person stands still and they are held.
  [[nodiscard]] bool references_follow_robot() const noexcept {
    return (state_ == SupervisorState::hold && collaborated_) || state_ == SupervisorState::safe_hold ||
           state_ == SupervisorState::fault || state_ == SupervisorState::controlled_lower;
  }
  // The references going down to the lowest posture along a minimum-jerk path.
  [[nodiscard]] bool lowering() const noexcept { return state_ == SupervisorState::controlled_lower; }
  [[nodiscard]] const SupervisorParameters& parameters() const noexcept { return p_; }

 private:
  // Streaks of each fact, and of cycles with every fact clear.
  void count(const CycleFacts& f) noexcept {
    const bool running = f.controller_active;
    feedback_lost_ = running && !f.drives_enabled ? feedback_lost_ + 1 : 0;
    person_bad_ = running && !f.person_ok ? person_bad_ + 1 : 0;
    person_invalid_ = running && !f.person_valid ? person_invalid_ + 1 : 0;
    encoder_bad_ = running && f.encoders_implausible > 0 ? encoder_bad_ + 1 : 0;
    references_bad_ = running && !f.references_consistent ? references_bad_ + 1 : 0;
    tilted_ = running && !f.box_level ? tilted_ + 1 : 0;
    // Unloaded hands count only on valid, fresh data (stale data says nothing about them).
    released_ = running && f.person_ok && f.person_valid && !f.person_loaded ? released_ + 1 : 0;
    loaded_ = running && f.person_loaded ? loaded_ + 1 : 0;
    tick_failed_ = running && !f.tick_ok ? tick_failed_ + 1 : 0;
    clamped_ = f.torques_clamped > 0 ? clamped_ + 1 : 0;
    overruns_ = f.overrun ? overruns_ + 1 : 0;
    not_finite_ = !f.outputs_finite;
    // Clear: nothing wrong now but the drives' feedback and the clock, whose single misses
    // (two loops on their own clocks drifting in phase) are clear while short of their streaks.
    const bool clear = !f.drive_fault && (!running || (f.person_ok && f.person_valid && f.tick_ok)) &&
                       f.outputs_finite && f.encoders_implausible == 0 && f.references_consistent && f.box_level &&
                       f.torques_clamped == 0 && feedback_lost_ < p_.feedback_lost_ticks &&
                       overruns_ < p_.overrun_ticks;
    clear_ = clear ? clear_ + 1 : 0;
  }

  // The person let go: their hands unloaded, or the box tilting about the robot's holds.
  [[nodiscard]] SupervisorCause let_go() const noexcept {
    if (released_ >= p_.release_ticks) return SupervisorCause::person_released;
    if (tilted_ >= p_.box_tilt_ticks) return SupervisorCause::box_tilting;
    return SupervisorCause::none;
  }

  [[nodiscard]] SupervisorCause watched_fault() const noexcept {
    if (not_finite_) return SupervisorCause::output_not_finite;
    if (feedback_lost_ >= p_.feedback_lost_ticks) return SupervisorCause::feedback_lost;
    if (tick_failed_ >= p_.qp_failure_ticks) return SupervisorCause::tick_failures;
    if (person_invalid_ >= p_.person_invalid_ticks) return SupervisorCause::person_invalid;
    if (person_bad_ >= p_.person_stale_ticks) return SupervisorCause::person_stale;
    if (encoder_bad_ >= p_.encoder_ticks) return SupervisorCause::encoder_implausible;
    if (references_bad_ >= p_.references_ticks) return SupervisorCause::references_jump;
    if (clamped_ >= p_.clamp_ticks) return SupervisorCause::torque_clamps;
    if (overruns_ >= p_.overrun_ticks) return SupervisorCause::overruns;
    return SupervisorCause::none;
  }

  SupervisorParameters p_;
  SupervisorState state_ = SupervisorState::init;
  int in_state_ = 0;
  int feedback_lost_ = 0, person_bad_ = 0, tick_failed_ = 0, clamped_ = 0, overruns_ = 0, clear_ = 0;
  int person_invalid_ = 0, encoder_bad_ = 0, released_ = 0, loaded_ = 0, references_bad_ = 0, tilted_ = 0;
  bool not_finite_ = false;
  bool collaborated_ = false;
};

inline const char* to_string(SupervisorState s) noexcept {
  switch (s) {
    case SupervisorState::init: return "init";
    case SupervisorState::enabling: return "enabling";
    case SupervisorState::hold: return "hold";
    case SupervisorState::collaborate: return "collaborate";
    case SupervisorState::safe_hold: return "safe_hold";
    case SupervisorState::hold_alone: return "hold_alone";
    case SupervisorState::fault: return "fault";
    case SupervisorState::controlled_lower: return "controlled_lower";
  }
  return "?";
}

inline const char* to_string(SupervisorCause c) noexcept {
  switch (c) {
    case SupervisorCause::none: return "none";
    case SupervisorCause::drives_commanded: return "drives commanded";
    case SupervisorCause::started: return "drives enabled, inputs ready, controller active";
    case SupervisorCause::hold_settled: return "hold settled";
    case SupervisorCause::recovered: return "recovered";
    case SupervisorCause::drive_fault: return "a drive lost (fault, EMCY, heartbeat or bus off)";
    case SupervisorCause::feedback_lost: return "drives' feedback lost";
    case SupervisorCause::person_stale: return "person's data stale or invalid";
    case SupervisorCause::tick_failures: return "controller ticks failing";
    case SupervisorCause::torque_clamps: return "torques clamped to their limits";
    case SupervisorCause::output_not_finite: return "an output not finite";
    case SupervisorCause::overruns: return "overruns";
    case SupervisorCause::person_invalid: return "person's data not finite or out of range";
    case SupervisorCause::encoder_implausible: return "an encoder jumping more than its velocity explains";
    case SupervisorCause::person_released: return "the person's hands let go of the box";
    case SupervisorCause::person_loaded: return "the person's hands carry the box again";
    case SupervisorCause::references_jump: return "the references left the box where the robot holds it";
    case SupervisorCause::box_tilting: return "the box tilting (the person let go)";
    case SupervisorCause::safe_hold_timeout: return "safe hold did not recover";
    case SupervisorCause::lowering_after_fault: return "a drive lost: lowering the box";
  }
  return "?";
}

}  // namespace ergolift::safety
