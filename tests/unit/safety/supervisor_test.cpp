// Supervisor, state by state: init → enabling when the drives are commanded; enabling →
// hold once the drives are enabled, the inputs ready and the controller active; hold →
// collaborate after hold_ticks; each watched fault engages safe_hold exactly when it has
// persisted its ticks (and not a tick before); safe_hold → hold after recover_ticks clear;
// a drive in fault latches fault from any state; nothing is allocated.
#include <gtest/gtest.h>

#include "ergolift/safety/supervisor.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift::safety;

CycleFacts running() {
  CycleFacts f;
  f.drives_commanded = f.drives_enabled = f.inputs_ready = f.controller_active = true;
  return f;
}

// A supervisor brought to `target` (hold or collaborate) on clean cycles.
Supervisor at(SupervisorState target, const SupervisorParameters& p = {}) {
  Supervisor s(p);
  CycleFacts f;
  f.drives_commanded = true;
  EXPECT_EQ(s.step(f).to, SupervisorState::enabling);
  EXPECT_EQ(s.step(running()).to, SupervisorState::hold);
  while (s.state() != target) s.step(running());
  return s;
}

TEST(Supervisor, StartsThroughEnablingAndHoldToCollaborate) {
  SupervisorParameters p;
  p.hold_ticks = 10;
  Supervisor s(p);
  EXPECT_FALSE(s.step(CycleFacts{}).changed);
  EXPECT_EQ(s.state(), SupervisorState::init);
  CycleFacts f;
  f.drives_commanded = true;
  Transition t = s.step(f);
  EXPECT_TRUE(t.changed);
  EXPECT_EQ(t.cause, SupervisorCause::drives_commanded);
  f.drives_enabled = true;  // not yet the inputs nor the controller
  EXPECT_FALSE(s.step(f).changed);
  t = s.step(running());
  EXPECT_EQ(t.from, SupervisorState::enabling);
  EXPECT_EQ(t.to, SupervisorState::hold);
  EXPECT_EQ(t.cause, SupervisorCause::started);
  for (int k = 1; k < 10; ++k) EXPECT_FALSE(s.step(running()).changed) << k;
  t = s.step(running());
  EXPECT_EQ(t.to, SupervisorState::collaborate);
  EXPECT_EQ(t.cause, SupervisorCause::hold_settled);
}

struct Fault {
  const char* name;
  void (*apply)(CycleFacts&);
  int SupervisorParameters::*ticks;
  SupervisorCause cause;
};

TEST(Supervisor, EachWatchedFaultEngagesSafeHoldAfterExactlyItsTicks) {
  const Fault faults[] = {
      {"feedback", [](CycleFacts& f) { f.drives_enabled = false; }, &SupervisorParameters::feedback_lost_ticks,
       SupervisorCause::feedback_lost},
      {"person", [](CycleFacts& f) { f.person_ok = false; }, &SupervisorParameters::person_stale_ticks,
       SupervisorCause::person_stale},
      {"tick", [](CycleFacts& f) { f.tick_ok = false; }, &SupervisorParameters::qp_failure_ticks,
       SupervisorCause::tick_failures},
      {"clamp", [](CycleFacts& f) { f.torques_clamped = 2; }, &SupervisorParameters::clamp_ticks,
       SupervisorCause::torque_clamps},
      {"overrun", [](CycleFacts& f) { f.overrun = true; }, &SupervisorParameters::overrun_ticks,
       SupervisorCause::overruns},
      {"person invalid", [](CycleFacts& f) { f.person_valid = false; }, &SupervisorParameters::person_invalid_ticks,
       SupervisorCause::person_invalid},
      {"encoder", [](CycleFacts& f) { f.encoders_implausible = 1; }, &SupervisorParameters::encoder_ticks,
       SupervisorCause::encoder_implausible},
      {"references", [](CycleFacts& f) { f.references_consistent = false; }, &SupervisorParameters::references_ticks,
       SupervisorCause::references_jump},
  };
  for (const Fault& fault : faults)
    for (SupervisorState from : {SupervisorState::hold, SupervisorState::collaborate}) {
      SupervisorParameters p;
      p.hold_ticks = from == SupervisorState::hold ? 1000 : 20;  // hold must not settle meanwhile
      Supervisor s = at(from, p);
      CycleFacts f = running();
      fault.apply(f);
      const int ticks = p.*fault.ticks;
      // One tick short, then a clean tick: the streak starts again.
      for (int k = 1; k < ticks; ++k) ASSERT_EQ(s.step(f).to, from) << fault.name << " " << k;
      if (from == SupervisorState::hold) {
        ASSERT_EQ(s.state(), from);
      }
      Supervisor fresh = at(from, p);
      for (int k = 1; k < ticks; ++k) fresh.step(f);
      const Transition t = fresh.step(f);
      EXPECT_TRUE(t.changed) << fault.name;
      EXPECT_EQ(t.from, from) << fault.name;
      EXPECT_EQ(t.to, SupervisorState::safe_hold) << fault.name;
      EXPECT_EQ(t.cause, fault.cause) << fault.name;
    }
}

TEST(Supervisor, AnOutputNotFiniteEngagesSafeHoldAtOnce) {
  Supervisor s = at(SupervisorState::collaborate);
  CycleFacts f = running();
  f.outputs_finite = false;
  const Transition t = s.step(f);
  EXPECT_EQ(t.to, SupervisorState::safe_hold);
  EXPECT_EQ(t.cause, SupervisorCause::output_not_finite);
}

TEST(Supervisor, SafeHoldReturnsToHoldOnlyAfterRecoverTicksClear) {
  SupervisorParameters p;
  p.recover_ticks = 30;
  p.hold_ticks = 10;
  Supervisor s = at(SupervisorState::collaborate, p);
  CycleFacts bad = running();
  bad.outputs_finite = false;
  ASSERT_EQ(s.step(bad).to, SupervisorState::safe_hold);
  for (int k = 0; k < 29; ++k) ASSERT_EQ(s.step(running()).to, SupervisorState::safe_hold) << k;
  CycleFacts late = running();
  late.person_ok = false;  // one unclear cycle restarts the count
  EXPECT_EQ(s.step(late).to, SupervisorState::safe_hold);
  CycleFacts miss = running();
  miss.drives_enabled = false;  // one cycle's feedback missing is not a fault yet: clear
  miss.overrun = true;          // nor one overrun
  EXPECT_EQ(s.step(miss).to, SupervisorState::safe_hold);
  for (int k = 0; k < 28; ++k) ASSERT_EQ(s.step(running()).to, SupervisorState::safe_hold) << k;
  const Transition t = s.step(running());
  EXPECT_EQ(t.to, SupervisorState::hold);
  EXPECT_EQ(t.cause, SupervisorCause::recovered);
}

TEST(Supervisor, ADriveInFaultLatchesFaultFromEveryStateThenLowersForGood) {
  for (SupervisorState from : {SupervisorState::init, SupervisorState::enabling, SupervisorState::hold,
                               SupervisorState::collaborate, SupervisorState::safe_hold}) {
    Supervisor s;
    if (from == SupervisorState::enabling) {
      CycleFacts f;
      f.drives_commanded = true;
      s.step(f);
    } else if (from != SupervisorState::init) {
      s = at(from == SupervisorState::safe_hold ? SupervisorState::collaborate : from);
      if (from == SupervisorState::safe_hold) {
        CycleFacts bad = running();
        bad.outputs_finite = false;
        s.step(bad);
      }
    }
    ASSERT_EQ(s.state(), from);
    CycleFacts f = running();
    f.drive_fault = true;
    const Transition t = s.step(f);
    EXPECT_EQ(t.to, SupervisorState::fault) << to_string(from);
    EXPECT_EQ(t.cause, SupervisorCause::drive_fault);
    EXPECT_FALSE(s.lowering());
    const int lower_ticks = s.parameters().fault_lower_ticks;
    for (int k = 1; k < lower_ticks; ++k) ASSERT_EQ(s.step(running()).to, SupervisorState::fault) << k;
    const Transition lower = s.step(running());
    EXPECT_EQ(lower.to, SupervisorState::controlled_lower);
    EXPECT_EQ(lower.cause, SupervisorCause::lowering_after_fault);
    EXPECT_TRUE(s.lowering());
    EXPECT_TRUE(s.references_follow_robot());
    for (int k = 0; k < 1000; ++k) ASSERT_EQ(s.step(f).to, SupervisorState::controlled_lower);
  }
}

TEST(Supervisor, ASafeHoldThatDoesNotRecoverLowersTheBoxAfterItsTicks) {
  SupervisorParameters p;
  p.hold_ticks = 20;
  Supervisor s = at(SupervisorState::collaborate, p);
  CycleFacts stale = running();
  stale.person_ok = false;
  while (s.state() != SupervisorState::safe_hold) s.step(stale);
  for (int k = 1; k < p.safe_hold_ticks; ++k) ASSERT_EQ(s.step(stale).to, SupervisorState::safe_hold) << k;
  const Transition t = s.step(stale);
  EXPECT_EQ(t.to, SupervisorState::controlled_lower);
  EXPECT_EQ(t.cause, SupervisorCause::safe_hold_timeout);
  // Final: clean data do not bring collaboration back.
  for (int k = 0; k < 2 * p.recover_ticks; ++k) ASSERT_EQ(s.step(running()).to, SupervisorState::controlled_lower);
}

TEST(Supervisor, ThePersonsHandsUnloadedForReleaseTicksEngageHoldAloneUntilTheyCarryAgain) {
  SupervisorParameters p;
  p.release_ticks = 30;
  p.recover_ticks = 40;
  p.hold_ticks = 10;
  Supervisor s = at(SupervisorState::collaborate, p);
  EXPECT_FALSE(s.person_grasps_released());
  CycleFacts unloaded = running();
  unloaded.person_loaded = false;
  for (int k = 1; k < 30; ++k) ASSERT_EQ(s.step(unloaded).to, SupervisorState::collaborate) << k;
  const Transition t = s.step(unloaded);
  EXPECT_EQ(t.to, SupervisorState::hold_alone);
  EXPECT_EQ(t.cause, SupervisorCause::person_released);
  EXPECT_TRUE(s.person_grasps_released());
  EXPECT_TRUE(s.references_held());
  EXPECT_FALSE(s.references_follow_robot());
  // Stale data says nothing about the hands: it does not count toward a release.
  Supervisor t2 = at(SupervisorState::collaborate, p);
  CycleFacts stale = unloaded;
  stale.person_ok = false;
  for (int k = 0; k < 40; ++k) EXPECT_NE(t2.step(stale).to, SupervisorState::hold_alone) << k;
  // Loaded again for recover_ticks: hold, then collaborate.
  for (int k = 1; k < 40; ++k) ASSERT_EQ(s.step(running()).to, SupervisorState::hold_alone) << k;
  const Transition back = s.step(running());
  EXPECT_EQ(back.to, SupervisorState::hold);
  EXPECT_EQ(back.cause, SupervisorCause::person_loaded);
  // A hold after collaborating follows the robot's own hands; the first one did not.
  EXPECT_TRUE(s.references_follow_robot());
  EXPECT_FALSE(at(SupervisorState::hold, p).references_follow_robot());
}

TEST(Supervisor, TheBoxTiltingForItsTicksEngagesHoldAloneAndKeepsItWhileTilted) {
  SupervisorParameters p;
  p.hold_ticks = 20;
  Supervisor s = at(SupervisorState::collaborate, p);
  CycleFacts tilted = running();
  tilted.box_level = false;
  for (int k = 1; k < p.box_tilt_ticks; ++k) ASSERT_EQ(s.step(tilted).to, SupervisorState::collaborate) << k;
  const Transition t = s.step(tilted);
  EXPECT_EQ(t.to, SupervisorState::hold_alone);
  EXPECT_EQ(t.cause, SupervisorCause::box_tilting);
  EXPECT_TRUE(s.person_grasps_released());
  for (int k = 0; k < 2 * p.recover_ticks; ++k) ASSERT_EQ(s.step(tilted).to, SupervisorState::hold_alone) << k;
  for (int k = 1; k < p.recover_ticks; ++k) ASSERT_EQ(s.step(running()).to, SupervisorState::hold_alone) << k;
  EXPECT_EQ(s.step(running()).to, SupervisorState::hold);
}

TEST(Supervisor, SafeHoldAndFaultFollowTheRobotsOwnHands) {
  Supervisor s = at(SupervisorState::collaborate);
  EXPECT_FALSE(s.references_held());
  EXPECT_FALSE(s.references_follow_robot());
  CycleFacts bad = running();
  bad.outputs_finite = false;
  ASSERT_EQ(s.step(bad).to, SupervisorState::safe_hold);
  EXPECT_TRUE(s.references_follow_robot());
  CycleFacts lost = running();
  lost.drive_fault = true;
  ASSERT_EQ(s.step(lost).to, SupervisorState::fault);
  EXPECT_TRUE(s.references_follow_robot());
  EXPECT_FALSE(s.person_grasps_released());
}

TEST(Supervisor, EveryStateStepsWithoutAllocating) {
  ergolift::test::HeapCounter counter;
  Supervisor s;
  CycleFacts f;
  f.drives_commanded = true;
  bool visited_hold_alone = false;
  for (int k = 0; k < 100000; ++k) {
    CycleFacts c = k < 10 ? f : running();
    if (k % 5000 == 4000) c.outputs_finite = false;
    if (k >= 60000 && k < 60100) c.person_loaded = false;  // hold_alone, then back
    if (k == 90000) c.drive_fault = true;
    const Transition t = s.step(c);
    visited_hold_alone = visited_hold_alone || t.to == SupervisorState::hold_alone;
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_EQ(s.state(), SupervisorState::controlled_lower);
  EXPECT_TRUE(visited_hold_alone);
}

}  // namespace
