#pragma once
// The robot computer's supervisor: a state machine over the facts of each cycle (the
// drives, the person's data, the tick's outcome, the clock), a pure function of those facts
// and its own counters. Each transition carries its cause. Allocation-free; no I/O: the loop
// reports the transitions after the run.
//
//   init ──drives commanded──▶ enabling ──enabled, inputs ready, controller active──▶ hold
//   hold ──hold_ticks in hold without a fault engaging──▶ collaborate
//   hold | collaborate ──a watched fault persists──▶ safe_hold ──recover_ticks clear──▶ hold
//   any ──a drive in fault──▶ fault (latched)
//
// The watched faults, each with the ticks it must persist: fresh feedback missing from the
// drives (feedback_lost_ticks), the person's data stale or invalid (person_stale_ticks), the
// tick not ok (qp_failure_ticks), a torque clamped to its limit (clamp_ticks), an overrun
// (overrun_ticks); an output that is not finite at once.
#include <cstdint>

namespace ergolift::safety {

enum class SupervisorState : std::uint8_t { init = 0, enabling, hold, collaborate, safe_hold, fault };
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
};

// What the loop knows at the end of one cycle.
struct CycleFacts {
  bool drives_commanded = false;   // the master is walking the drives to operation enabled
  bool drives_enabled = false;     // every drive enabled, with fresh feedback this cycle
  bool drive_fault = false;        // a drive in its fault state
  bool inputs_ready = false;       // the robot's sensors and the person's data are in
  bool controller_active = false;
  bool person_ok = true;           // the person's newest sample is fresh and valid
  bool tick_ok = true;             // the controller's tick (when active) was ok
  bool outputs_finite = true;
  int torques_clamped = 0;
  bool overrun = false;            // this cycle's work ended past the next deadline
};

// Ticks each fault must persist before it engages the reaction (1 ms ticks).
struct SupervisorParameters {
  // In hold, the box held and the references frozen, before collaborating: fixed, so that
  // the references are released while the person still stands (a late release would have
  // the references catch up with a person already lifting).
  int hold_ticks = 500;
  int feedback_lost_ticks = 5;
  int person_stale_ticks = 50;   // the scenario's human_state_max_age at 1 kHz
  int qp_failure_ticks = 5;
  int clamp_ticks = 20;
  int overrun_ticks = 3;
  int recover_ticks = 200;       // in safe_hold with every fact clear, before holding again
};

struct Transition {
  bool changed = false;
  SupervisorState from = SupervisorState::init, to = SupervisorState::init;
  SupervisorCause cause = SupervisorCause::none;
};

class Supervisor {
 public:
  explicit Supervisor(const SupervisorParameters& p = {}) noexcept : p_(p) {}

  Transition step(const CycleFacts& f) noexcept {
    count(f);
    const SupervisorState from = state_;
    SupervisorCause cause = SupervisorCause::none;
    if (state_ != SupervisorState::fault && f.drive_fault) {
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
          cause = watched_fault();
          if (cause != SupervisorCause::none) state_ = SupervisorState::safe_hold;
          else if (state_ == SupervisorState::hold && in_state_ + 1 >= p_.hold_ticks)
            state_ = SupervisorState::collaborate, cause = SupervisorCause::hold_settled;
          break;
        case SupervisorState::safe_hold:
          if (clear_ >= p_.recover_ticks) state_ = SupervisorState::hold, cause = SupervisorCause::recovered;
          break;
        case SupervisorState::fault:
          break;
      }
    }
    Transition t;
    t.changed = state_ != from;
    t.from = from;
    t.to = state_;
    t.cause = cause;
    in_state_ = t.changed ? 0 : in_state_ + 1;
    return t;
  }

  [[nodiscard]] SupervisorState state() const noexcept { return state_; }
  [[nodiscard]] const SupervisorParameters& parameters() const noexcept { return p_; }

 private:
  // Streaks of each fact, and of cycles with every fact clear.
  void count(const CycleFacts& f) noexcept {
    const bool running = f.controller_active;
    feedback_lost_ = running && !f.drives_enabled ? feedback_lost_ + 1 : 0;
    person_bad_ = running && !f.person_ok ? person_bad_ + 1 : 0;
    tick_failed_ = running && !f.tick_ok ? tick_failed_ + 1 : 0;
    clamped_ = f.torques_clamped > 0 ? clamped_ + 1 : 0;
    overruns_ = f.overrun ? overruns_ + 1 : 0;
    not_finite_ = !f.outputs_finite;
    // Clear: nothing wrong now but the drives' feedback and the clock, whose single misses
    // (two loops on their own clocks drifting in phase) are clear while short of their streaks.
    const bool clear = !f.drive_fault && (!running || (f.person_ok && f.tick_ok)) && f.outputs_finite &&
                       f.torques_clamped == 0 && feedback_lost_ < p_.feedback_lost_ticks &&
                       overruns_ < p_.overrun_ticks;
    clear_ = clear ? clear_ + 1 : 0;
  }

  [[nodiscard]] SupervisorCause watched_fault() const noexcept {
    if (not_finite_) return SupervisorCause::output_not_finite;
    if (feedback_lost_ >= p_.feedback_lost_ticks) return SupervisorCause::feedback_lost;
    if (tick_failed_ >= p_.qp_failure_ticks) return SupervisorCause::tick_failures;
    if (person_bad_ >= p_.person_stale_ticks) return SupervisorCause::person_stale;
    if (clamped_ >= p_.clamp_ticks) return SupervisorCause::torque_clamps;
    if (overruns_ >= p_.overrun_ticks) return SupervisorCause::overruns;
    return SupervisorCause::none;
  }

  SupervisorParameters p_;
  SupervisorState state_ = SupervisorState::init;
  int in_state_ = 0;
  int feedback_lost_ = 0, person_bad_ = 0, tick_failed_ = 0, clamped_ = 0, overruns_ = 0, clear_ = 0;
  bool not_finite_ = false;
};

inline const char* to_string(SupervisorState s) noexcept {
  switch (s) {
    case SupervisorState::init: return "init";
    case SupervisorState::enabling: return "enabling";
    case SupervisorState::hold: return "hold";
    case SupervisorState::collaborate: return "collaborate";
    case SupervisorState::safe_hold: return "safe_hold";
    case SupervisorState::fault: return "fault";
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
    case SupervisorCause::drive_fault: return "a drive in fault";
    case SupervisorCause::feedback_lost: return "drives' feedback lost";
    case SupervisorCause::person_stale: return "person's data stale or invalid";
    case SupervisorCause::tick_failures: return "controller ticks failing";
    case SupervisorCause::torque_clamps: return "torques clamped to their limits";
    case SupervisorCause::output_not_finite: return "an output not finite";
    case SupervisorCause::overruns: return "overruns";
  }
  return "?";
}

}  // namespace ergolift::safety
