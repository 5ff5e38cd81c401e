#pragma once
// The one table of the scenario's defaults: every number the paper (Rapetti et al., "A
// Control Approach for Human-Robot Ergonomic Payload Lifting", ICRA 2023) or the authors'
// released configuration fixes, each with its source. The scenario reader fills absent keys
// from here, the generator emits them into the scenario's headers, and the controller's and
// the planner's parameter structs start from them. models/scenarios/README.md documents
// each key; nothing else in the project writes these numbers.
//
// Header-only and constexpr, so that firmware/core may include it.
#include <array>
#include <string_view>

namespace ergolift::scenario::defaults {

// --- contacts --------------------------------------------------------------------------
// Static friction coefficient of every contact (authors' configuration: mu = 1/3).
inline constexpr double friction = 1.0 / 3.0;
// Yaw torque per newton of normal force, m (authors' configuration: 1/75).
inline constexpr double torsional_friction = 1.0 / 75.0;
// A foot's least normal force: unilaterality with a margin, N (authors' configuration).
inline constexpr double foot_min_normal_force = 10.0;
// A grasp's least compression into the box, N (paper, Sec. V-C: "a fixed compression
// wrench of 20 N, determined empirically"; the authors' code has none).
inline constexpr double grasp_min_normal_force = 20.0;
// The foot's centre-of-pressure rectangle in the sole frame, m (the authors' iCub sole).
inline constexpr std::array<double, 2> sole_x{-0.07, 0.12};
inline constexpr std::array<double, 2> sole_y{-0.045, 0.05};
// A grasp's compression direction in the handle frame: the handle's z.
inline constexpr std::array<double, 3> grasp_normal{0.0, 0.0, 1.0};

// --- the scenario ----------------------------------------------------------------------
inline constexpr std::array<double, 3> gravity{0.0, 0.0, -9.81};  // m/s², inertial frame

// --- controller and planner parameters (the scenario's `parameters:`) --------------------
// Controller period, s (the paper ran at 100 Hz; ergolift targets 1 kHz).
inline constexpr std::array<double, 1> control_period{0.001};
// K_d of the robot momentum task, linear then angular (authors' configuration).
inline constexpr std::array<double, 6> robot_momentum_gain{50, 50, 100, 0.25, 0.25, 0.25};
// K_p of the box pose task, position then orientation (authors' configuration).
inline constexpr std::array<double, 6> object_pose_kp{50, 50, 100, 1.25, 2.5, 1.25};
// K_d of the box pose task: 2 sqrt(K_p), critically damped.
inline constexpr std::array<double, 6> object_pose_kd{
    14.142135623730951, 14.142135623730951, 20,
    2.23606797749979,   3.1622776601683795, 2.23606797749979};
// CoM feedback in the linear momentum reference, 1/s: critically damped with K_d.
inline constexpr std::array<double, 3> robot_com_gain{12.5, 12.5, 25};
// Posture feedback in the angular momentum reference, 1/s (0: the paper's controller).
inline constexpr std::array<double, 1> robot_posture_momentum_gain{0};
// Robot postural task in the contacts' null space: K_p (1/s²) and K_d = 2 sqrt(K_p) (1/s).
inline constexpr std::array<double, 1> robot_postural_kp{50};
inline constexpr std::array<double, 1> robot_postural_kd{14.142135623730951};
// W_tau of each agent and the weight of the shoe-wrench regularisation (paper, eq. (13)).
inline constexpr std::array<double, 1> torque_weight_robot{1};
inline constexpr std::array<double, 1> torque_weight_human{1};
inline constexpr std::array<double, 1> human_foot_wrench_weight{1};
// Weight of |f|² in the QP cost: keeps the Hessian strictly convex.
inline constexpr std::array<double, 1> wrench_regularization{1e-6};
// K_track of the trajectory advancement and the largest change of psi in one tick
// (authors' configuration).
inline constexpr std::array<double, 1> advancement_gain{3000};
inline constexpr std::array<double, 1> advancement_max_step{0.5};
// Box heights of the reference postures, m (the lift of the paper's experiment, Sec. V).
inline constexpr std::array<double, 2> reference_heights{0.35, 0.75};
// Planner: weights of each agent's static joint torques (paper, Sec. IV-A).
inline constexpr std::array<double, 1> planner_torque_weight_robot{1};
inline constexpr std::array<double, 1> planner_torque_weight_human{10};
// The oldest person's state (publisher to tick, s) a robot-computer cycle counts as fresh:
// five periods of ergolift stream's 100 Hz; older samples are counted as stale ticks.
inline constexpr std::array<double, 1> human_state_max_age{0.05};
// The time constant (s) over which the robot computer's person follows each new sample
// (estimation/own_estimates.hpp): between the suit's samples the person is carried along
// their velocity, and a new sample corrects that over this time instead of in one step,
// which the advancement's gain on the person's hands turns into a force spike. Two of the
// stream's 100 Hz periods; 0 steps to each sample.
inline constexpr std::array<double, 1> human_state_time_constant{0.02};
// The robot's hands' weight in the box's estimate from the hands that hold it, against the
// person's (estimation/object_estimator.hpp). The paper estimated the box from the person's
// kinematics alone (0) and names that as the cause of its worst axis, yaw; the robot's
// encoders are local and fresh, so both count equally by default.
inline constexpr std::array<double, 1> object_estimate_robot_weight{0.5};

// --- the robot computer's safety layer (firmware/core/safety; firmware/rt/README.md) ----
// Neither the paper nor the authors' code has a supervisor: these are ergolift's, each the
// ticks (1 ms) a fact must persist before its reaction engages.
// In hold, box held and references frozen, before collaborating.
inline constexpr std::array<double, 1> supervisor_hold_ticks{500};
// Cycles without fresh feedback from every drive before safe_hold.
inline constexpr std::array<double, 1> supervisor_feedback_lost_ticks{5};
// Cycles with the person's data older than human_state_max_age before safe_hold.
inline constexpr std::array<double, 1> supervisor_person_stale_ticks{50};
// Ticks of the controller not ok (QP not optimal) before safe_hold.
inline constexpr std::array<double, 1> supervisor_qp_failure_ticks{5};
// Ticks with a torque clamped to its effort or rate limit before safe_hold.
inline constexpr std::array<double, 1> supervisor_clamp_ticks{20};
// Overrun cycles in a row before safe_hold.
inline constexpr std::array<double, 1> supervisor_overrun_ticks{3};
// Ticks of the person's data not finite or out of range before safe_hold (1: at once; the
// tick runs on the last valid sample).
inline constexpr std::array<double, 1> supervisor_person_invalid_ticks{1};
// Ticks with an encoder reading its velocity cannot explain before safe_hold (a single
// spike is replaced by the prediction).
inline constexpr std::array<double, 1> supervisor_encoder_ticks{3};
// Ticks of the person's hands carrying none of the box before hold_alone.
inline constexpr std::array<double, 1> supervisor_release_ticks{30};
// Ticks of the references (the box's pose from the person's hands) away from where the
// robot's own hands hold the box before safe_hold.
inline constexpr std::array<double, 1> supervisor_references_ticks{5};
// Ticks of the box tilted beyond box_tilt_tolerance before hold_alone (the person let go).
inline constexpr std::array<double, 1> supervisor_box_tilt_ticks{10};
// Ticks in safe_hold without recovering before the controlled lowering, and in fault (a
// drive lost) before it.
inline constexpr std::array<double, 1> supervisor_safe_hold_ticks{3000};
inline constexpr std::array<double, 1> supervisor_fault_lower_ticks{200};
// The controlled lowering's time for the whole reference path (top posture to the lowest),
// s; proportionally less from lower. A minimum-jerk profile: its peak speed is 1.875 times
// the mean.
inline constexpr std::array<double, 1> lowering_time{4};
// The controller's ladder when its QP fails: first the simpler problem (the same cones, the
// tasks' equalities in the cost with this weight against the torque terms'; 0: off), then
// the last torques for qp_failure_hold_ticks, then zero.
inline constexpr std::array<double, 1> relaxed_task_weight{1e4};
// The references move no robot joint faster than this fraction of its speed limit (the
// URDF's velocity): the tracking feedback keeps the rest.
inline constexpr std::array<double, 1> reference_speed_fraction{0.5};
inline constexpr std::array<double, 1> qp_failure_hold_ticks{10};
// Ticks in safe_hold with every fact clear before holding again.
inline constexpr std::array<double, 1> supervisor_recover_ticks{200};
// Largest shoe normal force of a valid sample of the person, N (a few body weights).
inline constexpr std::array<double, 1> person_max_shoe_force{3000};
// The release watch: the person's hands carry less than this fraction of the box's weight
// (shoes minus body weight minus momentum rate). Negative: off (to be calibrated on a real
// suit; firmware/core/include/ergolift/safety/person_check.hpp).
inline constexpr std::array<double, 1> person_release_load_fraction{-1};
// Largest distance between the box's position the person's hands imply and the box's
// position where the robot holds it, m, before the references count as jumped (the paper's
// box errors stay under 0.05 m).
inline constexpr std::array<double, 1> reference_tolerance{0.08};
// The box's up axis this far from the one it is held at is a box the person let go of, rad
// (the simulated lifts keep it within 10⁻⁵ rad; the paper's errors, from the person's
// kinematics, within about 0.1 rad).
inline constexpr std::array<double, 1> box_tilt_tolerance{0.25};
// An encoder's position beyond its velocities' trapezoidal integral by more than this is a
// spike, rad.
inline constexpr std::array<double, 1> encoder_tolerance{0.02};
// Largest change of a joint's torque command, effort limits per second (a step of the
// solution reaches the gearbox as a ramp); 0: no limit.
inline constexpr std::array<double, 1> torque_rate_limit{100};

// The parameters as a table, in the order models/scenarios/README.md lists them. A
// parameter with `any_size` takes a list of any length (the reference heights); every other
// takes exactly as many values as its default.
struct Parameter {
  std::string_view name;
  const double* values;
  int size;
  bool any_size = false;
};

template <std::size_t N>
constexpr Parameter parameter(std::string_view name, const std::array<double, N>& values,
                              bool any_size = false) {
  return {name, values.data(), static_cast<int>(N), any_size};
}

inline constexpr std::array<Parameter, 44> parameters{{
    parameter("control_period", control_period),
    parameter("robot_momentum_gain", robot_momentum_gain),
    parameter("object_pose_kp", object_pose_kp),
    parameter("object_pose_kd", object_pose_kd),
    parameter("robot_com_gain", robot_com_gain),
    parameter("robot_posture_momentum_gain", robot_posture_momentum_gain),
    parameter("robot_postural_kp", robot_postural_kp),
    parameter("robot_postural_kd", robot_postural_kd),
    parameter("torque_weight_robot", torque_weight_robot),
    parameter("torque_weight_human", torque_weight_human),
    parameter("human_foot_wrench_weight", human_foot_wrench_weight),
    parameter("wrench_regularization", wrench_regularization),
    parameter("advancement_gain", advancement_gain),
    parameter("advancement_max_step", advancement_max_step),
    parameter("reference_heights", reference_heights, true),
    parameter("planner_torque_weight_robot", planner_torque_weight_robot),
    parameter("planner_torque_weight_human", planner_torque_weight_human),
    parameter("human_state_max_age", human_state_max_age),
    parameter("human_state_time_constant", human_state_time_constant),
    parameter("object_estimate_robot_weight", object_estimate_robot_weight),
    parameter("supervisor_hold_ticks", supervisor_hold_ticks),
    parameter("supervisor_feedback_lost_ticks", supervisor_feedback_lost_ticks),
    parameter("supervisor_person_stale_ticks", supervisor_person_stale_ticks),
    parameter("supervisor_qp_failure_ticks", supervisor_qp_failure_ticks),
    parameter("supervisor_clamp_ticks", supervisor_clamp_ticks),
    parameter("supervisor_overrun_ticks", supervisor_overrun_ticks),
    parameter("supervisor_person_invalid_ticks", supervisor_person_invalid_ticks),
    parameter("supervisor_encoder_ticks", supervisor_encoder_ticks),
    parameter("supervisor_release_ticks", supervisor_release_ticks),
    parameter("supervisor_references_ticks", supervisor_references_ticks),
    parameter("supervisor_box_tilt_ticks", supervisor_box_tilt_ticks),
    parameter("supervisor_recover_ticks", supervisor_recover_ticks),
    parameter("supervisor_safe_hold_ticks", supervisor_safe_hold_ticks),
    parameter("supervisor_fault_lower_ticks", supervisor_fault_lower_ticks),
    parameter("lowering_time", lowering_time),
    parameter("relaxed_task_weight", relaxed_task_weight),
    parameter("reference_speed_fraction", reference_speed_fraction),
    parameter("qp_failure_hold_ticks", qp_failure_hold_ticks),
    parameter("person_max_shoe_force", person_max_shoe_force),
    parameter("person_release_load_fraction", person_release_load_fraction),
    parameter("reference_tolerance", reference_tolerance),
    parameter("box_tilt_tolerance", box_tilt_tolerance),
    parameter("encoder_tolerance", encoder_tolerance),
    parameter("torque_rate_limit", torque_rate_limit),
}};

}  // namespace ergolift::scenario::defaults
