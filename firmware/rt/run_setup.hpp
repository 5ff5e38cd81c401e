#pragma once
// What every mode of `ergolift-rt run` shares (run.cpp: lockstep and replay;
// run_realtime.cpp: the own clock): its options, and the robot computer configured from
// the compiled-in drives and parameters, the parameters file and the references file.
// Include the generated controller and drives headers before this one.
#include <cstdlib>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "ergolift/config/controller_config.hpp"
#include "ergolift/config/safety_config.hpp"
#include "ergolift/input_error.hpp"
#include "ergolift/platform/drives_table.hpp"
#include "ergolift/rt/robot_computer.hpp"
#include "ergolift/scenario/references.hpp"

namespace ergolift::rt {

using S = ERGOLIFT_RT_SCENARIO_TYPE;
using Computer = RobotComputer<S>;

struct Options {
  std::string parameters;  // empty: the generated scenario's
  std::string references;
  std::string can;      // udp:LOCAL:PEER | replay:DIR | socketcan[:LIST]
  std::string sensors;  // udp:LOCAL:PEER
  std::string record;
  std::string clock = "lockstep";  // lockstep | realtime
  int torque_tolerance = 2;
  int timeout_ms = 10000;
  // The own clock (run_realtime.cpp).
  bool require_rt = false;
  int priority = 80;  // SCHED_FIFO; 0: the default scheduler
  int cpu = -1;       // -1: the affinity the process has
  int cycles = 0;     // 0: until SIGINT or SIGTERM
  std::string human = "none";  // none | dds: the person's state from ergolift stream over DDS
};

// What the loop itself takes of the parameters (the controller takes the rest).
struct LoopSettings {
  double period_s = 0.0;
  double human_state_max_age_s = 0.0;
  double object_estimate_robot_weight = 0.5;
  double human_state_time_constant_s = 0.02;
};

inline constexpr const char* kRunUsage =
    "usage: ergolift-rt run --can udp:LOCAL:PEER --sensors udp:LOCAL:PEER --references FILE\n"
    "                       [--parameters FILE] [--record FILE] [--timeout-ms N]\n"
    "       ergolift-rt run --can replay:DIR [--parameters FILE] [--record FILE] [--torque-tolerance N]\n"
    "       ergolift-rt run --clock realtime --can socketcan[:IFACE,...|:BUS=IFACE,...]|udp:LOCAL:PEER\n"
    "                       --references FILE [--parameters FILE] [--cycles N] [--priority P] [--cpu C]\n"
    "                       [--require-rt] [--human none|dds] [--sensors udp:LOCAL:PEER]\n"
    "--clock lockstep (the default) follows the simulator's clock or a trace's; --clock realtime runs\n"
    "on the robot computer's own clock at the scenario's period (SCHED_FIFO priority P, memory\n"
    "locked, pinned to CPU C; --require-rt makes each one refused an error) and holds the drives\n"
    "enabled at zero torque (bring-up: the robot on its gantry), reporting overruns and wake-up latency;\n"
    "with --sensors (the base IMU and the feet's forces, and the start's localization, from\n"
    "`ergolift sim --realtime` or the robot's sensor bridge) the controller runs on its own estimates\n"
    "of the base and the box and reports each tick back;\n"
    "--human dds takes the person's state from `ergolift stream` over DDS (CYCLONEDDS_URI) into each cycle\n"
    "and reports its age, sequence gaps and the cycles on a state older than human_state_max_age.\n";

inline bool parse_int(const char* text, int& v, int min, int max = 1000000000) {
  if (text == nullptr) return false;
  char* end = nullptr;
  const long x = std::strtol(text, &end, 10);
  if (*text == '\0' || *end != '\0' || x < min || x > max) return false;
  v = static_cast<int>(x);
  return true;
}

// False after one line on stderr (the usage with it for an unknown option).
inline bool parse_run_options(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    auto text = [&](std::string& field) {
      if (v == nullptr) return false;
      field = v;
      ++i;
      return true;
    };
    bool ok = true;
    if (a == "--parameters") ok = text(o.parameters);
    else if (a == "--references") ok = text(o.references);
    else if (a == "--can") ok = text(o.can);
    else if (a == "--sensors") ok = text(o.sensors);
    else if (a == "--record") ok = text(o.record);
    else if (a == "--clock") ok = text(o.clock) && (o.clock == "lockstep" || o.clock == "realtime");
    else if (a == "--torque-tolerance") ok = parse_int(v, o.torque_tolerance, 0) && ++i;
    else if (a == "--timeout-ms") ok = parse_int(v, o.timeout_ms, 1) && ++i;
    else if (a == "--priority") ok = parse_int(v, o.priority, 0, 99) && ++i;
    else if (a == "--cpu") ok = parse_int(v, o.cpu, 0, 4095) && ++i;
    else if (a == "--cycles") ok = parse_int(v, o.cycles, 1) && ++i;
    else if (a == "--require-rt") o.require_rt = true;
    else if (a == "--human") ok = text(o.human) && (o.human == "none" || o.human == "dds");
    else {
      std::cerr << "ergolift-rt run: unknown option '" << a << "'\n" << kRunUsage;
      return false;
    }
    if (!ok) {
      std::cerr << "ergolift-rt run: " << a << ": missing or invalid value '" << (v ? v : "") << "'\n";
      return false;
    }
  }
  if (o.can.empty()) {
    std::cerr << "ergolift-rt run: --can is required\n" << kRunUsage;
    return false;
  }
  return true;
}

// The compiled-in drives and controller parameters (over which the parameters file, if
// any), with the given reference postures. False after one line on stderr.
inline bool configure(const Options& o, const std::string& references, Computer& computer,
                      platform::DrivesConfig& drives, LoopSettings* loop = nullptr,
                      control::ClockFunction clock = nullptr) {
  try {
    const scenario::ParameterSet set =
        o.parameters.empty() ? config::generated_parameters<S>()
                             : scenario::read_parameters_file(o.parameters, config::generated_parameters<S>());
    const std::string source = o.parameters.empty() ? "(compiled-in parameters)" : o.parameters;
    auto parameters = config::controller_parameters<S>(set, source, source + ": ");
    std::vector<std::string_view> names(S::Robot::joint_names.begin(), S::Robot::joint_names.end());
    config::set_postures(parameters, scenario::read_robot_postures(references, names, S::name), references);
    if (loop != nullptr) {
      loop->period_s = parameters.period;
      loop->human_state_max_age_s = set.at("human_state_max_age").at(0);
      if (!(loop->human_state_max_age_s > 0.0))
        throw InputError(source + ": human_state_max_age: must be positive, got " +
                         std::to_string(loop->human_state_max_age_s));
      loop->object_estimate_robot_weight = set.at("object_estimate_robot_weight").at(0);
      loop->human_state_time_constant_s = set.at("human_state_time_constant").at(0);
      if (!(loop->human_state_time_constant_s >= 0.0))
        throw InputError(source + ": human_state_time_constant: must be zero or positive, got " +
                         std::to_string(loop->human_state_time_constant_s));
    }
    drives = platform::drives_config(ERGOLIFT_RT_DRIVES_TYPE::table);
    std::string error;
    const safety::SafetyParameters safety = config::safety_parameters(set, source + ": ");
    if (!computer.configure(drives, parameters, error, clock, safety)) {
      std::cerr << "error: " << error << "\n";
      return false;
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return false;
  }
  return true;
}

int run_realtime(const Options& o);

}  // namespace ergolift::rt
