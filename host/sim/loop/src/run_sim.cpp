// The `ergolift-sim` command line and its output files.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

#include "ergolift/parse_number.hpp"
#include "ergolift/scenario/scenario.hpp"
#include "ergolift/scenario/atomic_file.hpp"
#include "ergolift/sim/fault_injection.hpp"
#include "ergolift/sim/simulation.hpp"

namespace ergolift::sim {
namespace {

std::string num(double x) {
  if (!std::isfinite(x)) return "null";
  std::ostringstream o;
  o << std::setprecision(9) << x;
  return o.str();
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

constexpr const char* kUsage =
    "usage: ergolift-sim [--scenario FILE] [--motion lift|updown|cycles:N[:SEED]|FILE] [--out DIR] [--json]\n"
    "                    [--references FILE [--planned-subdivisions N]]\n"
    "                    [--duration S] [--shoe-noise N,NM] [--seed K]\n"
    "                    [--robot-heights LOW,HIGH] [--robot-reach whole-body|arms]\n"
    "                    [--robot-stand-height H] [--robot-trunk-weights SQUAT,PATH]\n"
    "                    [--human-heights LOW,HIGH]\n"
    "                    [--robot-elbow-margin RAD] [--robot-joint-margin RAD]\n"
    "                    [--reference-postures N]\n"
    "                    [--advancement-gain K] [--human-weld-timeconst S] [--rotating-grips]\n"
    "                    [--drives none|memory|udp:LOCAL:PEER [--sensors udp:LOCAL:PEER]\n"
    "                     [--realtime [--human none|state|suit] [--human-rate HZ]]]\n"
    "                    [--base truth|estimate [--imu-noise RAD,RAD_S]] [--box truth|estimate]\n"
    "                    [--record-trace DIR [--trace-epoch S]] [--log-every N] [--no-plots]\n"
    "                    [--inject FAULT@TIME[,FAULT@TIME...]]\n"
    "  Lifts the box of the paper scenario with the simulated robot (MuJoCo) and a\n"
    "  kinematically driven person; writes DIR/log.csv, DIR/log.mcap (ROS 2 messages),\n"
    "  DIR/report.json, DIR/references.yaml (the robot's reference postures, written before\n"
    "  the run: what `ergolift-rt run --references` reads with --drives udp) and PNG plots\n"
    "  drawn by gnuplot (default DIR: sim_out). --json prints\n"
    "  the report on stdout. The person holds the box's handles, squatting as low as that\n"
    "  takes; --human-heights makes them stand with their hands at those heights instead.\n"
    "  --realtime paces the world at wall-clock time for `ergolift-rt run --clock realtime`\n"
    "  (the drives answering on the tunnel as CiA 402 drives do, the base IMU and the feet's\n"
    "  forces on --sensors; the robot computer estimates its base and the box itself), and\n"
    "  --human publishes the person over DDS at --human-rate (default 100 Hz): their true\n"
    "  state as `ergolift stream` does (state), or what the suit and shoes measure (suit: ROS 2\n"
    "  sensor_msgs/Imu and geometry_msgs/WrenchStamped, for `ergolift stream --input dds`).\n"
    "  --inject (with --drives memory; over udp only peer_garbage) injects faults into the\n"
    "  run at their times, e.g. let_go:one@2.5,person_stop:1@3 (the list:\n"
    "  host/sim/loop/README.md); the report gives the robot computer's supervisor's\n"
    "  transitions and its final state. --motion cycles:N[:SEED] is the long run: N lifts and\n"
    "  lowerings with the person's timing varied; report.json's long_run gives psi, the box's\n"
    "  height and the robot's joints at each return to the bottom against the first, the\n"
    "  memory and the compute per tick at the start and at the end.\n"
    "  Exit status 1\n"
    "  when the lift fails (robot falls, box drops, QP fails persistently), 2 on bad input\n"
    "  or when the plots cannot be made.\n";

// Writes `text` to `path` through a temporary file in the same folder.
void write_file(const std::filesystem::path& path, const std::string& text) {
  std::string error;
  if (!ergolift::write_file_atomically(path.string(), text, error)) throw std::runtime_error(error);
}

constexpr double kMaxDuration = 14400.0;  // s

// The command line, one argument at a time.
struct Arguments {
  int argc;
  char** argv;
  int i = 0;
  std::string a;  // the argument being read

  std::string value() {
    if (i + 1 >= argc) throw ergolift::InputError(a + ": missing value");
    return argv[++i];
  }
  double number(const std::string& v) const {
    double x = 0;
    if (!ergolift::parse_finite_number(v, x)) throw ergolift::InputError(a + ": '" + v + "' is not a number");
    return x;
  }
  // The next argument as two numbers A,B (`form` names them in the error).
  std::array<double, 2> two_numbers(const char* form) {
    const std::string v = value();
    const auto comma = v.find(',');
    if (comma == std::string::npos) throw ergolift::InputError(a + ": expected " + form);
    return {number(v.substr(0, comma)), number(v.substr(comma + 1))};
  }
};

// The options that place the agents and make their references; false for another argument.
bool read_scene_option(Arguments& args, SimOptions& opt) {
  const std::string& a = args.a;
  if (a == "--robot-heights" || a == "--human-heights") {
    const auto v = args.two_numbers("LOW,HIGH");
    double* h = a == "--robot-heights" ? opt.robot_heights : opt.human_heights;
    h[0] = v[0];
    h[1] = v[1];
    if (!(h[0] > 0 && h[1] > h[0])) throw ergolift::InputError(a + ": expected 0 < LOW < HIGH");
    // The person then stands at those hand heights instead of holding the handles.
    if (a == "--human-heights") opt.human_at_handles = false;
  } else if (a == "--robot-reach") {
    const std::string v = args.value();
    if (v != "whole-body" && v != "arms") throw ergolift::InputError("--robot-reach: '" + v + "' is whole-body or arms");
    opt.robot_whole_body = v == "whole-body";
  } else if (a == "--robot-stand-height") {
    opt.robot_stand_height = args.number(args.value());
    if (!(opt.robot_stand_height > 0)) throw ergolift::InputError("--robot-stand-height: must be positive");
  } else if (a == "--robot-trunk-weights") {
    const auto v = args.two_numbers("SQUAT,PATH");
    opt.robot_squat_trunk_weight = v[0];
    opt.robot_path_trunk_weight = v[1];
    if (!(opt.robot_squat_trunk_weight > 0 && opt.robot_path_trunk_weight > 0))
      throw ergolift::InputError(a + ": the weights must be positive");
  } else if (a == "--robot-elbow-margin") {
    opt.robot_elbow_margin = args.number(args.value());
    if (opt.robot_elbow_margin < 0) throw ergolift::InputError("--robot-elbow-margin: must not be negative");
  } else if (a == "--robot-joint-margin") {
    opt.robot_joint_margin = args.number(args.value());
    if (opt.robot_joint_margin < 0) throw ergolift::InputError("--robot-joint-margin: must not be negative");
  } else if (a == "--reference-postures") {
    const double n = args.number(args.value());
    if (!(n >= 2 && n <= 32 && n == std::floor(n)))
      throw ergolift::InputError("--reference-postures: must be a whole number from 2 to 32");
    opt.reference_postures = static_cast<int>(n);
  } else {
    return false;
  }
  return true;
}

// The options of the run itself (motion, world, drives, sensors, log); false for another
// argument.
bool read_run_option(Arguments& args, SimOptions& opt) {
  const std::string& a = args.a;
  if (a == "--scenario") {
    opt.scenario = args.value();
  } else if (a == "--motion") {
    opt.motion = args.value();
  } else if (a == "--references") {
    opt.references_in = args.value();
  } else if (a == "--planned-subdivisions") {
    const double n = args.number(args.value());
    if (!(n >= 1 && n <= 31 && n == std::floor(n)))
      throw ergolift::InputError("--planned-subdivisions: must be a whole number from 1 to 31");
    opt.planned_subdivisions = static_cast<int>(n);
  } else if (a == "--duration") {
    opt.duration = args.number(args.value());
    if (!(opt.duration > 0)) throw ergolift::InputError("--duration: must be positive");
    // Every tick's measures are kept for the report (closed_loop_measures.hpp): four hours of
    // simulated time at 1 kHz are about a gigabyte.
    if (opt.duration > kMaxDuration)
      throw ergolift::InputError("--duration: " + std::string(args.argv[args.i]) + " s is beyond " +
                                 std::to_string(static_cast<int>(kMaxDuration)) + " s (four hours)");
  } else if (a == "--advancement-gain") {
    opt.advancement_gain = args.number(args.value());
    if (opt.advancement_gain < 0) throw ergolift::InputError("--advancement-gain: must not be negative");
  } else if (a == "--human-weld-timeconst") {
    opt.human_weld_timeconst = args.number(args.value());
    if (!(opt.human_weld_timeconst >= 0.002))
      throw ergolift::InputError("--human-weld-timeconst: must be at least 0.002 s (two steps)");
  } else if (a == "--drives") {
    opt.drives = args.value();
    if (opt.drives != "none" && opt.drives != "memory" && opt.drives.rfind("udp:", 0) != 0)
      throw ergolift::InputError("--drives: '" + opt.drives + "' is none, memory or udp:LOCAL:PEER");
  } else if (a == "--inject") {
    opt.inject = args.value();
    (void)parse_faults(opt.inject);  // the error names the entry before anything runs
  } else if (a == "--box") {
    opt.box = args.value();
    if (opt.box != "truth" && opt.box != "estimate")
      throw ergolift::InputError("--box: '" + opt.box + "' is truth or estimate");
  } else if (a == "--base") {
    opt.base = args.value();
    if (opt.base != "truth" && opt.base != "estimate")
      throw ergolift::InputError("--base: '" + opt.base + "' is truth or estimate");
  } else if (a == "--sensors") {
    opt.sensors = args.value();
  } else if (a == "--realtime") {
    opt.realtime = true;
  } else if (a == "--human") {
    opt.human = args.value();
    if (opt.human != "none" && opt.human != "state" && opt.human != "suit")
      throw ergolift::InputError("--human: '" + opt.human + "' is none, state or suit");
  } else if (a == "--human-rate") {
    opt.human_rate = args.number(args.value());
    if (!(opt.human_rate >= 1.0 && opt.human_rate <= 1000.0))
      throw ergolift::InputError("--human-rate: must be between 1 and 1000 Hz");
  } else if (a == "--record-trace") {
    opt.trace_dir = args.value();
  } else if (a == "--trace-epoch") {
    const double s = args.number(args.value());
    if (!(s >= 1e9 && s <= 9e9 && s == std::floor(s)))
      throw ergolift::InputError("--trace-epoch: '" + std::string(args.argv[args.i]) +
                                 "' is not a whole number of seconds since 1970 after 2001");
    opt.trace_epoch_s = static_cast<std::int64_t>(s);
  } else if (a == "--log-every") {
    const double n = args.number(args.value());
    if (!(n >= 1 && n == std::floor(n))) throw ergolift::InputError("--log-every: must be a whole number of ticks, at least 1");
    opt.log_every = static_cast<int>(n);
  } else if (a == "--rotating-grips") {
    opt.keep_hand_orientation = false;
  } else if (a == "--seed") {
    opt.seed = static_cast<unsigned>(args.number(args.value()));
  } else if (a == "--shoe-noise") {
    const auto v = args.two_numbers("N,NM");
    opt.shoe_force_noise = v[0];
    opt.shoe_moment_noise = v[1];
    if (opt.shoe_force_noise < 0 || opt.shoe_moment_noise < 0)
      throw ergolift::InputError("--shoe-noise: must not be negative");
  } else if (a == "--imu-noise") {
    const auto v = args.two_numbers("RAD,RAD_S");
    opt.imu_orientation_noise = v[0];
    opt.imu_gyro_noise = v[1];
    if (opt.imu_orientation_noise < 0 || opt.imu_gyro_noise < 0)
      throw ergolift::InputError("--imu-noise: must not be negative");
  } else {
    return false;
  }
  return true;
}

struct CommandLine {
  SimOptions opt;
  std::string out_dir = "sim_out";
  bool json = false;
  bool plots = true;
  bool help = false;  // --help: the rest is not read
};

// Throws ergolift::InputError naming the argument on bad input.
CommandLine read_command_line(int argc, char** argv) {
  CommandLine cl;
#ifdef ERGOLIFT_DEFAULT_SCENARIO
  cl.opt.scenario = ERGOLIFT_DEFAULT_SCENARIO;
#endif
  Arguments args{argc, argv, 0, {}};
  for (args.i = 1; args.i < argc; ++args.i) {
    args.a = argv[args.i];
    const std::string& a = args.a;
    if (a == "--help" || a == "-h") {
      cl.help = true;
      return cl;
    } else if (a == "--out") {
      cl.out_dir = args.value();
    } else if (a == "--json") {
      cl.json = true;
    } else if (a == "--no-plots") {
      cl.plots = false;
    } else if (!read_run_option(args, cl.opt) && !read_scene_option(args, cl.opt)) {
      throw ergolift::InputError("unknown argument '" + a + "' (see --help)");
    }
  }
  if (cl.opt.scenario.empty()) throw ergolift::InputError("--scenario: no scenario file given");
  if (cl.opt.drives.rfind("udp:", 0) == 0 && cl.opt.sensors.empty())
    throw ergolift::InputError("--drives udp: needs --sensors udp:LOCAL:PEER");
  if (cl.opt.realtime && cl.opt.drives.rfind("udp:", 0) != 0)
    throw ergolift::InputError("--realtime: the robot computer runs on its own clock in another process: "
                               "needs --drives udp:LOCAL:PEER --sensors udp:LOCAL:PEER");
  if (cl.opt.human != "none" && !cl.opt.realtime)
    throw ergolift::InputError("--human " + cl.opt.human + ": the person goes over DDS to a robot computer on its own clock: needs --realtime");
  return cl;
}

}  // namespace

std::string report_json(const SimReport& r) {
  std::ostringstream o;
  const char* axes[] = {"x", "y", "z"};
  o << "{\n  \"motion\": " << quoted(r.motion) << ",\n  \"drives\": " << quoted(r.drives)
    << ",\n  \"duration\": " << num(r.duration)
    << ",\n  \"ticks\": " << r.ticks << ",\n  \"failed\": " << (r.failed ? "true" : "false")
    << ",\n  \"failure\": " << quoted(r.failure) << ",\n  \"box_height\": {\"min\": " << num(r.box_height[0])
    << ", \"max\": " << num(r.box_height[1]) << "},\n  \"box_position_error\": {";
  for (int a = 0; a < 3; ++a)
    o << (a ? ", " : "") << "\"" << axes[a] << "\": {\"max\": " << num(r.position_error[a].max)
      << ", \"rms\": " << num(r.position_error[a].rms) << "}";
  const char* rpy[] = {"roll", "pitch", "yaw"};
  o << "},\n  \"box_orientation_error\": {\"max\": " << num(r.orientation_error.max)
    << ", \"rms\": " << num(r.orientation_error.rms);
  for (int a = 0; a < 3; ++a)
    o << ", \"" << rpy[a] << "\": {\"max\": " << num(r.orientation_axis[a].max)
      << ", \"rms\": " << num(r.orientation_axis[a].rms) << "}";
  o << "},\n"
    << "  \"grasp_compression_min\": " << num(r.compression_min) << ",\n"
    << "  \"robot_grasp_compression_min\": " << num(r.compression_min_robot) << ",\n"
    << "  \"planned_grasp_compression_min\": " << num(r.planned_compression_min) << ",\n"
    << "  \"robot_cop_margin_min\": " << num(r.cop_margin_min) << ",\n"
    << "  \"robot_torque_ratio_max\": " << num(r.torque_ratio_max) << ",\n"
    << "  \"reference_speed_ratio_max\": " << num(r.reference_speed_ratio_max) << ",\n"
    << "  \"torque_limit_exceeded\": " << (r.torque_limit_exceeded ? "true" : "false") << ",\n"
    << "  \"robot_joint_limit_excess_max\": " << num(r.joint_limit_excess_max) << ",\n"
    << "  \"robot_joint_limit_excess_joint\": " << quoted(r.joint_limit_excess_joint) << ",\n"
    << "  \"robot_joint_limit_excess_time\": " << num(r.joint_limit_excess_time) << ",\n"
    << "  \"psi\": {\"min\": " << num(r.psi_min) << ", \"max\": " << num(r.psi_max) << "},\n"
    << "  \"following\": {\"lag_ms\": " << num(r.follow_lag_ms)
    << ", \"hand_height_error_max\": " << num(r.follow_error_max) << "},\n"
    << "  \"human_torque_rms\": {\"with_robot\": " << num(r.human_torque_rms)
    << ", \"carrying_alone\": " << num(r.human_torque_rms_alone)
    << ", \"reduction_percent\": " << num(r.human_torque_reduction) << "},\n"
    << "  \"qp_failed_ticks\": " << r.qp_failed_ticks << ",\n"
    << "  \"qp_relaxed_ticks\": " << r.qp_relaxed_ticks << ",\n"
    << "  \"tick_compute_ms\": {\"p50\": " << num(r.tick_ms_p50) << ", \"p99\": " << num(r.tick_ms_p99)
    << ", \"max\": " << num(r.tick_ms_max) << "},\n"
    << "  \"scene\": {\"robot_hand_height\": [" << num(r.robot_hand_height[0]) << ", "
    << num(r.robot_hand_height[1]) << "], \"human_hand_height\": [" << num(r.human_hand_height[0])
    << ", " << num(r.human_hand_height[1]) << "]},\n"
    << "  \"advancement_gain\": " << num(r.advancement_gain) << ",\n";
  if (r.torque_clamped_ticks > 0) o << "  \"torque_clamped_ticks\": " << r.torque_clamped_ticks << ",\n";
  if (r.peer_malformed_sent > 0) o << "  \"peer_malformed_datagrams_sent\": " << r.peer_malformed_sent << ",\n";
  if (r.long_run)
    o << "  \"long_run\": {\"cycles\": " << r.long_run_cycles << ", \"psi_at_bottom\": [" << num(r.long_run_psi_at_bottom[0])
      << ", " << num(r.long_run_psi_at_bottom[1]) << "], \"psi_drift\": " << num(r.long_run_psi_drift)
      << ", \"box_height_at_bottom_m\": [" << num(r.long_run_box_height_at_bottom[0]) << ", "
      << num(r.long_run_box_height_at_bottom[1]) << "], \"box_height_drift_m\": " << num(r.long_run_box_height_drift)
      << ", \"posture_drift_rad\": " << num(r.long_run_posture_drift)
      << ", \"foot_drift_m\": " << num(r.long_run_foot_drift) << ", \"rss_mb\": {\"first\": "
      << num(r.long_run_rss_mb[0]) << ", \"last\": " << num(r.long_run_rss_mb[1]) << ", \"max\": " << num(r.long_run_rss_mb[2])
      << "}, \"tick_compute_ms_first_tenth\": {\"p50\": " << num(r.long_run_tick_ms_first[0]) << ", \"p99\": "
      << num(r.long_run_tick_ms_first[1]) << "}, \"tick_compute_ms_last_tenth\": {\"p50\": " << num(r.long_run_tick_ms_last[0])
      << ", \"p99\": " << num(r.long_run_tick_ms_last[1]) << "}},\n";
  if (!r.supervisor_final_state.empty()) {
    o << "  \"supervisor\": {\"inject\": " << quoted(r.inject) << ", \"final_state\": " << quoted(r.supervisor_final_state)
      << ", \"can_frames_lost\": " << r.can_frames_lost << ", \"encoder_readings_replaced\": " << r.encoder_readings_replaced
      << ", \"torque_rate_max_per_s\": " << num(r.torque_rate_max)
      << ", \"torque_rate_limited_ticks\": " << r.torque_rate_limited_ticks << ", \"transitions\": [";
    for (std::size_t i = 0; i < r.supervisor_events.size(); ++i) {
      const auto& e = r.supervisor_events[i];
      o << (i ? ", " : "") << "{\"time_s\": " << num(e.time) << ", \"from\": " << quoted(e.from) << ", \"to\": " << quoted(e.to)
        << ", \"cause\": " << quoted(e.cause) << "}";
    }
    o << "]},\n";
  }
  if (r.realtime)
    o << "  \"realtime\": {\"periods\": " << r.realtime_periods << ", \"overruns\": " << r.realtime_overruns
      << ", \"missed_deadlines\": " << r.realtime_missed_deadlines
      << ", \"periods_without_report\": " << r.realtime_periods_without_report
      << ", \"wake_up_p99_us\": " << num(r.realtime_wake_up_p99_us) << ", \"wake_up_max_us\": " << num(r.realtime_wake_up_max_us)
      << ", \"person_samples\": " << r.person_samples << "},\n";
  if (r.base == "estimate")
    o << "  \"base_estimate\": {\"position_error_max\": " << num(r.base_position_error_max)
      << ", \"velocity_error_max\": " << num(r.base_velocity_error_max)
      << ", \"orientation_error_max\": " << num(r.base_orientation_error_max)
      << ", \"stance_switches\": " << r.base_stance_switches << "},\n";
  if (r.box == "estimate")
    o << "  \"box_estimate\": {\"position_error_max\": " << num(r.box_estimate_position_error_max)
      << ", \"orientation_error_max\": " << num(r.box_estimate_orientation_error_max)
      << ", \"yaw_error_max\": " << num(r.box_estimate_yaw_error_max) << "},\n";
  o
    << "  \"wall_time\": " << num(r.wall_time) << ",\n"
    << "  \"summary\": " << quoted(report_summary(r)) << "\n}\n";
  return o.str();
}

std::string report_summary(const SimReport& r) {
  char line[256];
  std::string t;
  auto add = [&](const char* fmt, auto... v) {
    std::snprintf(line, sizeof line, fmt, v...);
    t += line;
  };
  const std::string result = r.failed ? "FAILED, " + r.failure : "completed";
  add("%s: %.2f s simulated (drives: %s) in %.1f s: %s\n", r.motion.c_str(), r.duration,
      r.drives.c_str(), r.wall_time, result.c_str());
  add("  box height %.3f to %.3f m\n", r.box_height[0], r.box_height[1]);
  add("  box position error max x %.1f  y %.1f  z %.1f mm (paper: under 50 mm)\n",
      1e3 * r.position_error[0].max, 1e3 * r.position_error[1].max, 1e3 * r.position_error[2].max);
  add("  box orientation error max roll %.2g  pitch %.2g  yaw %.2g rad\n", r.orientation_axis[0].max,
      r.orientation_axis[1].max, r.orientation_axis[2].max);
  add("  robot grasp compression min %.1f N in simulation, %.1f N planned (paper: at least 20 N)\n",
      r.compression_min, r.planned_compression_min);
  if (std::isfinite(r.cop_margin_min))
    add("  robot centre of pressure at least %.1f mm inside the feet\n", 1e3 * r.cop_margin_min);
  else
    add("  robot centre of pressure: a foot lost the ground\n");
  add("  robot torques up to %.2f of the drives' limits%s; reference joint speeds up to %.2f of theirs\n",
      r.torque_ratio_max, r.torque_limit_exceeded ? " (EXCEEDED)" : "", r.reference_speed_ratio_max);
  if (r.torque_clamped_ticks > 0)
    add("  robot torques clamped to the drives' limits in %llu ticks\n",
        static_cast<unsigned long long>(r.torque_clamped_ticks));
  if (!r.supervisor_final_state.empty()) {
    if (!r.inject.empty()) t += "  faults injected: " + r.inject + "\n";
    if (r.peer_malformed_sent > 0)
      t += "  malformed datagrams sent to the robot computer: " + std::to_string(r.peer_malformed_sent) + "\n";
    if (r.long_run) {
      char b[512];
      std::snprintf(b, sizeof b,
                    "  long run: %d bottom holds; against the first: psi %.4f, box height %.2f mm, robot joints "
                    "%.4f rad, its foot %.1f mm at most; memory %.1f -> %.1f MB (max %.1f); compute per tick p50/p99 %.3f/%.3f ms "
                    "in the first tenth, %.3f/%.3f ms in the last\n",
                    r.long_run_cycles, r.long_run_psi_drift, r.long_run_box_height_drift * 1e3, r.long_run_posture_drift,
                    r.long_run_foot_drift * 1e3, r.long_run_rss_mb[0], r.long_run_rss_mb[1], r.long_run_rss_mb[2], r.long_run_tick_ms_first[0],
                    r.long_run_tick_ms_first[1], r.long_run_tick_ms_last[0], r.long_run_tick_ms_last[1]);
      t += b;
    }
    t += "  supervisor:";
    for (const auto& e : r.supervisor_events) {
      if (e.to == "enabling" || (e.to == "hold" && e.from == "enabling")) continue;
      add(" %s -> %s at %.3f s (%s);", e.from.c_str(), e.to.c_str(), e.time, e.cause.c_str());
    }
    t += " final state " + r.supervisor_final_state + "\n";
  }
  if (r.joint_limit_excess_max > 0.0)
    add("  robot joints up to %.3f rad beyond their position limits (%s at t = %.2f s; no hard stops in the simulation)\n",
        r.joint_limit_excess_max, r.joint_limit_excess_joint.c_str(), r.joint_limit_excess_time);
  else
    add("  robot joints within their position limits\n");
  if (std::isfinite(r.follow_lag_ms))
    add("  following: psi %.2f to %.2f, the robot's reference hands %.0f ms behind the person's, "
        "%.1f mm apart at most\n", r.psi_min, r.psi_max, r.follow_lag_ms, 1e3 * r.follow_error_max);
  else
    add("  following: psi %.2f to %.2f (the person's hands stay within 1 cm)\n", r.psi_min, r.psi_max);
  add("  person's joint torque RMS %.1f N m with the robot, %.1f N m alone: %.1f %% %s\n",
      r.human_torque_rms, r.human_torque_rms_alone, std::abs(r.human_torque_reduction),
      r.human_torque_reduction >= 0.0 ? "less" : "MORE");
  add("  controller compute per tick p50 %.3f ms, p99 %.3f ms; %d failed QP ticks", r.tick_ms_p50,
      r.tick_ms_p99, r.qp_failed_ticks);
  if (r.qp_relaxed_ticks > 0) add(", %d on the simpler problem (the tasks as costs)", r.qp_relaxed_ticks);
  add("\n");
  if (r.realtime)
    add("  on wall-clock time: %llu periods, %llu overruns (%llu deadlines missed), wake-up p99 %.0f us, max %.0f us; "
        "%llu periods without a report from the robot computer; %llu person samples published\n",
        static_cast<unsigned long long>(r.realtime_periods), static_cast<unsigned long long>(r.realtime_overruns),
        static_cast<unsigned long long>(r.realtime_missed_deadlines), r.realtime_wake_up_p99_us, r.realtime_wake_up_max_us,
        static_cast<unsigned long long>(r.realtime_periods_without_report), static_cast<unsigned long long>(r.person_samples));
  if (r.base == "estimate")
    add("  robot base estimated from the IMU and the stance foot: error max %.2f mm, %.2f mm/s, %.2g rad; %ld stance switches\n",
        1e3 * r.base_position_error_max, 1e3 * r.base_velocity_error_max, r.base_orientation_error_max,
        r.base_stance_switches);
  if (r.box == "estimate")
    add("  box estimated from the hands that hold it: error max %.2f mm, %.2g rad (yaw %.2g rad)\n",
        1e3 * r.box_estimate_position_error_max, r.box_estimate_orientation_error_max, r.box_estimate_yaw_error_max);
  return t;
}

std::string log_csv(const SimReport& r, const std::vector<SimSample>& log) {
  std::ostringstream o;
  o << std::setprecision(9);
  o << "time,p_object_x,p_object_y,p_object_z,p_object_des_x,p_object_des_y,p_object_des_z,"
       "error_x,error_y,error_z,orientation_error,psi,compression_min,robot_com_x,robot_com_y,"
       "robot_com_z,robot_com_des_x,robot_com_des_y,robot_com_des_z,robot_cop_x,robot_cop_y,cop_margin,"
       "human_torque_norm,human_torque_norm_alone,tick_status,tick_ms";
  const char* comps[] = {"fx", "fy", "fz", "nx", "ny", "nz"};
  for (const auto& c : r.contact_names)
    for (const char* k : comps) o << "," << c << "_" << k;
  o << "\n";
  for (const auto& s : log) {
    o << s.time;
    for (double v : s.p_object) o << "," << v;
    for (double v : s.p_object_des) o << "," << v;
    for (double v : s.error) o << "," << v;
    o << "," << s.orientation_error << "," << s.psi << "," << s.compression_min;
    for (double v : s.robot_com) o << "," << v;
    for (double v : s.robot_com_des) o << "," << v;
    o << "," << s.robot_cop[0] << "," << s.robot_cop[1] << "," << s.cop_margin << "," << s.human_torque_norm << "," << s.human_torque_norm_alone
      << "," << s.tick_status << "," << s.tick_ms;
    for (double v : s.wrenches) o << "," << v;
    o << "\n";
  }
  return o.str();
}

int run_sim(int argc, char** argv) {
  try {
    CommandLine cl = read_command_line(argc, argv);
    if (cl.help) {
      std::cout << kUsage;
      return 0;
    }
    SimOptions& opt = cl.opt;
    std::filesystem::create_directories(cl.out_dir);
    opt.references_out = (std::filesystem::path(cl.out_dir) / "references.yaml").string();
    if (opt.motion != "lift" && opt.motion != "updown" && opt.motion.rfind("cycles:", 0) != 0 &&
        !std::filesystem::exists(opt.motion))
      throw ergolift::InputError("--motion: '" + opt.motion + "' is neither lift, updown, cycles:N nor a file");
    std::vector<SimSample> log;
    const bool tty = isatty(fileno(stderr));
    const SimReport r = run_paper_simulation(opt, &log, [&](double t, double d, const SimSample& s) {
      if (!tty && std::fmod(t, 1.0) > 1e-9) return;
      std::fprintf(stderr, "%ssim t = %5.2f / %.2f s  box error [%+.3f %+.3f %+.3f] m  psi %.3f%s",
                   tty ? "\r" : "", t, d, s.error[0], s.error[1], s.error[2], s.psi, tty ? "" : "\n");
    });
    if (tty) std::fprintf(stderr, "\n");
    std::filesystem::create_directories(cl.out_dir);
    write_file(std::filesystem::path(cl.out_dir) / "log.csv", log_csv(r, log));
    write_file(std::filesystem::path(cl.out_dir) / "log.mcap", log_mcap(r, log));
    const std::string report = report_json(r);
    write_file(std::filesystem::path(cl.out_dir) / "report.json", report);
    if (cl.plots) write_plots(cl.out_dir, r);
    if (cl.json)
      std::cout << report;
    else
      std::cout << report_summary(r);
    if (r.failed) {
      std::fprintf(stderr, "ergolift-sim: the lift failed: %s\n", r.failure.c_str());
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ergolift-sim: %s\n", e.what());
    return 2;
  }
}

}  // namespace ergolift::sim
