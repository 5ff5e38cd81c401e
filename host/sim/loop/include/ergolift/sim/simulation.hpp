#pragma once
// `ergolift sim`: the collaborative controller of the paper scenario lifting the box with
// the simulated robot (world.hpp) and a kinematically driven person (human_motion.hpp).
//
// One tick per MuJoCo step (1 ms of simulated time, the controller's period):
//   1. the person's configuration q_H(t) from the motion; ν_H, ν̇_H by central differences
//      (step 1 ms); their hands' frame poses (generated kinematics) move the mocap bodies;
//   2. the controller's inputs from the world: robot pose, joints and mixed velocity, box
//      pose and mixed twist; the person's state; the shoe wrenches and the momentum rate
//      (below), through the same ControllerInputs the robot computer fills;
//   3. tick(); the robot torques go to the motors; one mj_step.
// Shoe wrenches: what force shoes would measure. With the wrenches the box applied to the
// person's hands in the last step (the mocap welds' constraint forces, moved to the hand
// frames), the base rows of the person's dynamics M ν̇ + h − J_handsᵀ w_hands =
// [0; τ] + J_feetᵀ w_feet give 6 equations for the feet's 12; their minimum-norm
// (least-squares) solution splits the load between the feet. Gaussian noise of the
// configured standard deviations is added. The momentum rate is the central difference
// of the person's centroidal momentum along the motion.
// The person's joint torques are the joint rows of the same equation; as a comparison, the
// same motion carrying the whole box: each hand holds half the box's weight (static
// estimate, the box's acceleration is neglected).
#include <functional>
#include <cstdint>
#include <string>
#include <vector>

namespace ergolift::sim {

struct SimOptions {
  std::string scenario;             // scenario file (kernels: the paper scenario)
  std::string motion = "lift";      // lift | updown | a motion file (human_motion.hpp)
  // A references file of `ergolift plan` (planned_postures.hpp): the built-in motions then go
  // through its postures (the person's path, the robot's references, the start); empty: the
  // postures at the handles below.
  std::string references_in;
  int planned_subdivisions = 3;     // nodes per interval between planned postures (refined_plan.hpp)
  double duration = -1.0;           // s; < 0: the motion's duration
  double shoe_force_noise = 0.0;    // N, standard deviation per force component
  double shoe_moment_noise = 0.0;   // N m, per moment component
  // With base "estimate": the IMU's white noise, standard deviations per axis, of its
  // orientation (rad) and of its gyro (rad/s); the controller sees the IMU's orientation
  // and angular velocity as measured.
  double imu_orientation_noise = 0.0;
  double imu_gyro_noise = 0.0;
  unsigned seed = 1;
  // The box's heights (m above the soles: the handles' height): where the world starts with
  // the box at the robot's hands, and where the lift ends (for a motion file: the robot's
  // second reference posture, references_on_the_box_path below). The paper lifts from 0.35
  // to 0.75 m.
  double robot_heights[2] = {0.35, 0.75};
  // How the robot reaches the box: with its whole body (posture_at_handles.hpp: from a
  // standing scene at robot_stand_height, the soles where they are, the centre of mass above
  // them, the legs bending for a low box), or with its arms alone from standing scenes at
  // robot_heights (config::StandingScene: the box only as low and as high as the arms reach).
  bool robot_whole_body = true;
  double robot_stand_height = 0.60;
  // The robot's whole-body solves weight its trunk (the pelvis's orientation and the torso's
  // joints) against its other coordinates: `robot_squat_trunk_weight` as it bends down from
  // its standing scene to the low box (100, as the person's: it squats, its trunk leaning
  // only once its ankles reach their limits), `robot_path_trunk_weight` along the box's path
  // from there (1: its pelvis takes its share of the rise, and of the reach near the top,
  // where the elbows reach their bound). With 100 along the path too, the lift lost a foot
  // near the top; with 1 on the way down, the robot stooped (knees at 0.27 rad) and lost a
  // foot at 1.99 s.
  double robot_squat_trunk_weight = 100.0;
  double robot_path_trunk_weight = 1.0;
  // The person's hands at the box's handles all along (posture_at_handles.hpp: they squat as
  // low as that takes, balanced, the feet where the low scene put them), at
  // human_path_nodes postures as the box goes from the low height to the high one;
  // or, with human_at_handles false, the person's standing scenes at human_heights, their
  // hands that high above the soles wherever the box is (the welds then keep the offset).
  bool human_at_handles = true;
  int human_path_nodes = 17;
  double human_heights[2] = {0.95, 1.10};
  // The robot scenes keep the elbows this far (rad) inside their limits. A straight arm is a
  // singularity of the hand's position: near it the swivel of an arm held at a point has
  // almost no inertia and no stiffness, and the up-and-down motion tipped the robot with
  // 0.3 and 0.5 rad (lift and up-and-down both within every measure with 0.6 and 0.7).
  double robot_elbow_margin = 0.6;
  // Every robot joint of the reference postures stays this far (rad) inside its limits: the
  // postural task tracks with errors of a few hundredths, and the simulation has no hard
  // stops. iCub 3's deepest squat put r_hip_pitch's reference on its limit and the joint
  // 0.016 rad past it.
  double robot_joint_margin = 0.03;
  // The robot's reference postures: `reference_postures` of them on the box's path along the
  // person's motion (robot_references.hpp), or the low and high robot scenes.
  bool references_on_the_box_path = true;
  // 17 for the squat lift: each segment's end changes the reference joint velocities at
  // once, and with 5 the robot's CoP margin dropped to 32 mm at the middle posture (74 mm
  // with 17, 63 with 9).
  int reference_postures = 17;
  // Overrides of the scenario's controller parameters (< 0: the scenario's value).
  double advancement_gain = -1.0;
  // World (world.hpp): time constant of the person's grasp welds.
  double human_weld_timeconst = 0.01;  // s
  // The person's grips (mocap bodies) follow the hand frames' positions and keep their
  // initial orientations (the wrists keep the box level), or follow the hand frames fully.
  bool keep_hand_orientation = true;
  // The robot's joints: "none" reads and commands them in the world directly; "memory" goes
  // through the robot computer's CAN stack (firmware/rt: the drives' master and the
  // controller) and simulated CiA 402 drives on an in-memory bus (the scenario's drives
  // section; one cycle of feedback delay and the drives' quantisation); "udp:LOCAL:PEER"
  // does the same with `ergolift-rt run` in another process, the drives' frames over the
  // UDP tunnel and the other sensors over `sensors` (robot_computer_link.hpp).
  std::string drives = "none";
  std::string sensors;              // udp:LOCAL:PEER, with drives udp
  // With drives udp: the world paced at wall-clock time for `ergolift-rt run --clock
  // realtime` on its own clock, which estimates its base and the box itself and takes the
  // person's state over DDS (realtime_robot_link.hpp).
  bool realtime = false;
  // With realtime: the person's state over DDS ("state": the true state as `ergolift stream`
  // publishes it; "suit": what the suit and the shoes measure, for `ergolift stream --input
  // dds`), at human_rate (person_broadcast.hpp).
  std::string human = "none";
  double human_rate = 100.0;  // Hz
  // The robot's floating base the controller sees: "truth" (the world's) or "estimate"
  // (estimation::BaseEstimator on an ideal IMU, the joints and the feet's measured normal
  // forces, as the robot computer would estimate it; sensor_model.hpp).
  std::string base = "truth";
  // The box's pose and twist the controller sees: "truth" (the world's) or "estimate"
  // (estimation::ObjectEstimator on the kinematics of the robot's hands, at the base the
  // controller sees, and of the person's, weighted by the scenario's
  // object_estimate_robot_weight).
  std::string box = "truth";
  int robot_computer_timeout_ms = 10000;  // udp: longest wait for the robot computer's answer
  int robot_computer_startup_ms = 60000;  // udp: longest wait for it to start answering
  // With drives memory: record a hardware-in-loop trace (firmware/rt trace.hpp) here.
  std::string trace_dir;
  // Its start on the epoch clock in seconds (a fixed one records the same bytes every time);
  // 0: the wall clock's second when it is written.
  std::int64_t trace_epoch_s = 0;
  // Where to write the robot's reference postures the run uses (a references file that
  // `ergolift-rt run --references` reads), before the run starts; empty: nowhere.
  std::string references_out;
  int log_every = 10;               // ticks between log rows
  // The simulated grasp compression and CoP margin count from this time on: MuJoCo's soft
  // welds start with no residual and no force and build it within about two of their time
  // constants (on the reference models the first step gave 17.3 N of the planned 20 N).
  double force_settle_time = 0.02;  // s
  // Failure thresholds.
  double fall_height_ratio = 0.8;   // fall: root height below this fraction of its start
  double box_drop = 0.15;           // m, box below its desired height by more than this
  int qp_failure_ticks = 50;        // consecutive failed QPs
  // Faults injected with the robot computer in the loop (fault_injection.hpp: FAULT@TIME,...).
  std::string inject;
};

// One log row (every log_every ticks).
struct SimSample {
  double time = 0.0;
  double p_object[3]{}, p_object_des[3]{}, error[3]{};
  double orientation_error = 0.0;  // rad, angle of R R_desᵀ
  double psi = 0.0;
  double compression_min = 0.0;    // N, smallest simulated grasp compression
  double robot_com[3]{};
  double robot_com_des[3]{};             // the controller's CoM reference
  double human_torque_norm = 0.0;        // N m, with the robot
  double human_torque_norm_alone = 0.0;  // N m, carrying the whole box
  double cop_margin = 0.0;               // m
  double robot_cop[2]{};                 // m, world xy of the feet's centre of pressure
  int tick_status = 0;
  double tick_ms = 0.0;
  std::vector<double> wrenches;          // f*, 6 per contact, scenario order
};

struct AxisStats {
  double max = 0.0, rms = 0.0;
};

struct SupervisorEvent {
  double time = 0.0;  // s into the run
  std::string from, to, cause;
};

struct SimReport {
  std::string motion;
  std::string drives;               // none | memory
  double duration = 0.0;            // simulated s
  int ticks = 0;
  bool failed = false;
  std::string failure;              // why, when failed
  double box_height[2]{};           // m, the simulated box's lowest and highest height
  AxisStats position_error[3];      // m, x y z
  AxisStats orientation_error;      // rad, the angle between the box and its desired orientation
  AxisStats orientation_axis[3];    // rad, its roll, pitch, yaw parts (sk(R R_desᵀ)ᵛ, world axes)
  double compression_min = 0.0;     // N, simulated robot grasp welds (the person's welds are
  double compression_min_robot = 0.0;  // kinematic and do not squeeze: README.md)
  double planned_compression_min = 0.0;  // N, the QP's f* grasp normal forces
  double cop_margin_min = 0.0;      // m, robot CoP inside its support polygon (> 0 inside)
  double torque_ratio_max = 0.0;    // max |τ_j| / effort_j of the commanded torques
  double reference_speed_ratio_max = 0.0;  // max |ṡ_des,j| / velocity limit_j of the references
  bool torque_limit_exceeded = false;
  // How far the simulated robot's joints went beyond their URDF position limits (rad; 0 when
  // they stayed within), which joint and when. The simulated joints have no hard stops and
  // the controller has no joint-limit task, so this is measured, not prevented.
  double joint_limit_excess_max = 0.0;
  std::string joint_limit_excess_joint;
  double joint_limit_excess_time = 0.0;
  double psi_min = 0.0, psi_max = 0.0;
  // Following: the height of the robot's reference hands at ψ (the posture s_des(ψ) on the
  // robot's standing feet) against the person's hands, both from where they started. The lag
  // is the delay of the person's rise that best matches the robot's (NaN when the person's
  // hands move less than 1 cm); the error is the largest difference without delay.
  double follow_lag_ms = 0.0;
  double follow_error_max = 0.0;    // m
  double human_torque_rms = 0.0;        // N m, with the robot
  double human_torque_rms_alone = 0.0;  // N m, carrying the whole box
  double human_torque_reduction = 0.0;  // %
  int qp_failed_ticks = 0;
  int qp_relaxed_ticks = 0;  // ticks on the simpler problem's torques (the QP infeasible)
  double tick_ms_p50 = 0.0, tick_ms_p99 = 0.0, tick_ms_max = 0.0;  // controller compute
  double wall_time = 0.0;           // s
  std::vector<std::string> contact_names;
  // The scene: hand heights above the soles (mean of both hands) in the robot's two
  // reference postures and the person's low and high postures.
  double robot_hand_height[2]{}, human_hand_height[2]{};
  double advancement_gain = 0.0;    // the value used
  // With SimOptions::base "estimate": the estimate against the world's base, over the run.
  std::string base = "truth";
  double base_position_error_max = 0.0;   // m
  double base_velocity_error_max = 0.0;   // m/s
  double base_orientation_error_max = 0.0;  // rad, the IMU's
  long base_stance_switches = 0;
  // With SimOptions::box "estimate": the box's estimate against the world's box.
  std::string box = "truth";
  double box_estimate_position_error_max = 0.0;     // m
  double box_estimate_orientation_error_max = 0.0;  // rad
  double box_estimate_yaw_error_max = 0.0;          // rad, about the world's z
  // With SimOptions::realtime: the world's pacing and the robot computer's reports.
  bool realtime = false;
  std::uint64_t realtime_periods = 0, realtime_overruns = 0, realtime_missed_deadlines = 0;
  std::uint64_t realtime_periods_without_report = 0;
  double realtime_wake_up_p99_us = 0.0, realtime_wake_up_max_us = 0.0;
  std::uint64_t person_samples = 0;  // published over DDS (--human)
  // Ticks whose commanded torques were clamped to the drives' effort limits.
  std::uint64_t torque_clamped_ticks = 0;
  // The robot computer's supervisor (--drives memory): its transitions, its last state, the
  // faults injected (--inject), the CAN frames they lost and the encoder readings replaced.
  std::string inject;
  std::vector<SupervisorEvent> supervisor_events;
  std::string supervisor_final_state;
  std::uint64_t can_frames_lost = 0, encoder_readings_replaced = 0;
  // The largest change of a joint's torque between two commands, in effort limits per second
  // (before the rate limit), and the ticks the rate limit changed a command.
  double torque_rate_max = 0.0;
  // The long run (--motion cycles:N; long_run.hpp): at the end of each bottom hold, against
  // the first: psi, the box's height [m], the robot's joints [rad], its first foot's place
  // [m]; resident memory [MB]
  // first, last, largest; the controller's compute per tick [ms] p50 and p99 over the first
  // and the last tenth of the run.
  bool long_run = false;
  int long_run_cycles = 0;
  double long_run_psi_at_bottom[2]{}, long_run_psi_drift = 0.0;
  double long_run_box_height_at_bottom[2]{}, long_run_box_height_drift = 0.0;
  double long_run_posture_drift = 0.0;
  double long_run_foot_drift = 0.0;  // m, in the ground plane
  double long_run_rss_mb[3]{};
  double long_run_tick_ms_first[2]{}, long_run_tick_ms_last[2]{};
  // Malformed datagrams the simulator sent the robot computer (--inject peer_garbage, udp).
  std::uint64_t peer_malformed_sent = 0;
  std::uint64_t torque_rate_limited_ticks = 0;
};

// Runs the paper scenario. Throws ergolift::InputError / std::runtime_error on bad input.
// progress(t, duration) is called every 0.1 s of simulated time.
SimReport run_paper_simulation(const SimOptions& options, std::vector<SimSample>* log = nullptr,
                               const std::function<void(double, double, const SimSample&)>& progress = {});

// Writes rep.follow_lag_ms and rep.follow_error_max from the robot's reference hand height
// and the person's hand height at every tick (period dt).
void measure_following(const std::vector<double>& z_robot, const std::vector<double>& z_person, double dt,
                       SimReport& rep);

std::string report_json(const SimReport& r);
// The measures in a few lines of text (printed by ergolift-sim, and in report.json).
std::string report_summary(const SimReport& r);
std::string log_csv(const SimReport& r, const std::vector<SimSample>& log);

// The same log as MCAP bytes (mcap_log.cpp), ROS 2 profile, CDR messages: PointStamped for
// /box/position, /box/position_desired, /box/position_error, /robot/com, /robot/com_desired;
// Float64 for /box/orientation_error, /controller/psi, /human/torque_norm,
// /human/torque_norm_alone; WrenchStamped for /contacts/<name>/wrench (the QP's f*).
std::string log_mcap(const SimReport& r, const std::vector<SimSample>& log);

// PNG plots of DIR/log.csv (written by log_csv), rendered by gnuplot: box_position.png,
// box_tracking_error.png, contact_wrenches.png, psi_and_com.png, human_torque.png. The
// script (DIR/plots.gp) stays beside them. gnuplot writes into a temporary folder and the
// plots are moved into DIR only when every one was made. Throws std::runtime_error with one
// line (gnuplot missing, its exit status, a missing log) otherwise.
std::vector<std::string> write_plots(const std::string& dir, const SimReport& r);

// The `ergolift-sim` command line (see --help); returns the exit status.
int run_sim(int argc, char** argv);

}  // namespace ergolift::sim
