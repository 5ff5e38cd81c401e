// The build machine's half of the bare-metal test (firmware/baremetal, .ci/cross-arm-none-eabi):
// sets up the paper scenario's standing scene as `ergolift-rt bench` does (the compiled-in
// parameters, the scene's own posture, the person swaying), then either
//   header FILE    writes it as the header the image compiles in: the controller's parameters,
//                  the activation inputs and the inputs of each tick, as flat lists of doubles
//                  (ergolift/baremetal/scene_fields.hpp) in hexadecimal, exact;
//   compare FILE   reads the image's console output (the torques as IEEE-754 bit patterns)
//                  and compares it with the same cycles run here, from the same lists.
// Exit status: 0 the image agrees, 1 it does not or its output is incomplete, 2 bad arguments.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ergolift/gen/paper/controller.hpp"  // first: the controller is compiled once, in its library
#include "ergolift/baremetal/cycle.hpp"
#include "ergolift/baremetal/scene_fields.hpp"
#include "ergolift/config/controller_config.hpp"
#include "ergolift/config/standing_scene.hpp"

namespace {

using S = ergolift::gen::paper::Scenario;
using Controller = ergolift::gen::paper::Controller;
using Parameters = ergolift::control::ControllerParameters<S>;
using Inputs = ergolift::control::ControllerInputs<S>;
using Outputs = ergolift::control::ControllerOutputs<S>;
namespace baremetal = ergolift::baremetal;
namespace config = ergolift::config;

// Enough to see the references move and the supervisor leave its first states, few enough
// for the emulator to run in seconds.
constexpr int kTicks = 10;
constexpr int kJoints = S::Robot::n_joints;

struct Scene {
  std::vector<double> parameters, activation;
  std::vector<std::vector<double>> ticks;
};

class ListWriter {
 public:
  explicit ListWriter(std::vector<double>& out) : out_(out) {}
  void operator()(double& x) { out_.push_back(x); }

 private:
  std::vector<double>& out_;
};

template <class T>
std::vector<double> list_of(T x) {
  std::vector<double> out;
  ListWriter writer(out);
  baremetal::fields(x, writer);
  return out;
}

template <class T>
T from_list(const std::vector<double>& list) {
  T x{};
  if (!baremetal::read_fields(x, list.data(), static_cast<int>(list.size()))) {
    std::cerr << "ergolift-baremetal-scene: a list does not match its fields\n";
    std::exit(1);
  }
  return x;
}

// The scene as ergolift-rt bench sets it up without files.
config::StandingScene<S> standing_scene() {
  const std::string source = "(compiled-in parameters)";
  const Parameters parameters =
      config::controller_parameters<S>(config::generated_parameters<S>(), source, source + ": ");
  return config::StandingScene<S>::make(
      parameters, config::find_arm_joints<S, S::Robot>(ergolift::control::Agent::robot),
      config::find_arm_joints<S, S::Human>(ergolift::control::Agent::human), 0.55);
}

// The inputs of tick k, as the bench's.
Inputs tick_inputs(const config::StandingScene<S>& scene, int k) {
  Inputs in;
  scene.sway(1e-3 * static_cast<double>(k), in);
  return in;
}

Scene lists_of(const config::StandingScene<S>& scene) {
  Scene lists;
  lists.parameters = list_of(scene.parameters);
  lists.activation = list_of(scene.inputs);
  for (int k = 0; k < kTicks; ++k) lists.ticks.push_back(list_of(tick_inputs(scene, k)));
  return lists;
}

struct TickResult {
  baremetal::CycleResult cycle;
  int qp_iterations = 0;
  Eigen::Matrix<double, kJoints, 1> tau;
};

// The cycles from `parameters`, activated with `activation`, on tick_inputs(k).
template <class TickInputs>
std::vector<TickResult> run_cycles(const Parameters& parameters, const Inputs& activation,
                                   TickInputs tick_inputs) {
  const auto controller = std::make_unique<Controller>();
  if (controller->configure(parameters) != ergolift::control::ControllerStatus::ok ||
      controller->activate(activation) != ergolift::control::ControllerStatus::ok) {
    std::cerr << "ergolift-baremetal-scene: the controller rejected the scene\n";
    std::exit(1);
  }
  baremetal::Cycle<S> cycle(*controller, parameters);
  std::vector<TickResult> results;
  const auto out = std::make_unique<Outputs>();
  for (int k = 0; k < kTicks; ++k) {
    const auto in = std::make_unique<Inputs>(tick_inputs(k));
    TickResult r;
    r.cycle = cycle.step(*in, *out);
    r.qp_iterations = out->qp_iterations;
    r.tau = out->tau_robot;
    results.push_back(r);
  }
  return results;
}

// The cycles the image runs: on the objects read back from the lists it compiles in.
std::vector<TickResult> run_cycles(const Scene& scene) {
  const auto parameters = std::make_unique<Parameters>(from_list<Parameters>(scene.parameters));
  const auto activation = std::make_unique<Inputs>(from_list<Inputs>(scene.activation));
  return run_cycles(*parameters, *activation, [&](int k) {
    return from_list<Inputs>(scene.ticks[static_cast<std::size_t>(k)]);
  });
}

bool same_bits(const TickResult& a, const TickResult& b) {
  return a.cycle.tick == b.cycle.tick && a.cycle.torques_clamped == b.cycle.torques_clamped &&
         a.cycle.state == b.cycle.state && a.qp_iterations == b.qp_iterations &&
         std::memcmp(a.tau.data(), b.tau.data(), sizeof(double) * kJoints) == 0;
}

void write_list(std::ostream& o, const std::vector<double>& list) {
  o << "{";
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i % 4 == 0) o << "\n    ";
    const double x = list[i];
    if (std::isinf(x))
      o << (x < 0 ? "-" : "") << "std::numeric_limits<double>::infinity()";
    else
      o << std::hexfloat << x << std::defaultfloat;
    o << ",";
  }
  o << "}";
}

int write_header(const std::string& path) {
  const auto direct = std::make_unique<config::StandingScene<S>>(standing_scene());
  const Scene scene = lists_of(*direct);
  for (const auto* list : {&scene.parameters, &scene.activation})
    for (double x : *list)
      if (std::isnan(x)) {
        std::cerr << "ergolift-baremetal-scene: a NaN in the scene\n";
        return 1;
      }
  // Every field the controller reads has to travel: the cycles on the objects as they were
  // set up and on their copies read back from the lists must agree to the bit.
  const std::vector<TickResult> set_up =
      run_cycles(direct->parameters, direct->inputs, [&](int k) { return tick_inputs(*direct, k); });
  const std::vector<TickResult> copied = run_cycles(scene);
  for (int k = 0; k < kTicks; ++k)
    if (!same_bits(set_up[static_cast<std::size_t>(k)], copied[static_cast<std::size_t>(k)])) {
      std::cerr << "ergolift-baremetal-scene: tick " << k
                << " differs on the scene read back from its lists: a field of the controller's "
                   "parameters or inputs is missing from ergolift/baremetal/scene_fields.hpp\n";
      return 1;
    }
  std::ostringstream o;
  o << "// The paper scenario's standing scene for the bare-metal image, written by\n"
       "// ergolift-baremetal-scene (tests/baremetal) from the project's configuration code;\n"
       "// the lists' order is ergolift/baremetal/scene_fields.hpp's. Do not edit.\n"
       "#pragma once\n#include <limits>\n#include <string_view>\n\n"
       "namespace ergolift::baremetal::scene {\n\n"
    << "inline constexpr std::string_view scenario = \"" << S::name << "\";\n"
    << "inline constexpr int parameter_count = " << scene.parameters.size() << ";\n"
    << "inline constexpr int input_count = " << scene.activation.size() << ";\n"
    << "inline constexpr int ticks = " << kTicks << ";\n\n"
    << "inline constexpr double parameters[parameter_count] = ";
  write_list(o, scene.parameters);
  o << ";\n\n// The inputs the controller is activated with.\n"
       "inline constexpr double activation[input_count] = ";
  write_list(o, scene.activation);
  o << ";\n\n// The inputs of each tick.\ninline constexpr double inputs[ticks][input_count] = {";
  for (const auto& list : scene.ticks) {
    write_list(o, list);
    o << ",";
  }
  o << "};\n\n}  // namespace ergolift::baremetal::scene\n";
  // Rewritten only when changed, so that an unchanged scene rebuilds nothing.
  {
    std::ifstream old(path, std::ios::binary);
    std::ostringstream current;
    current << old.rdbuf();
    if (old && current.str() == o.str()) return 0;
  }
  std::ofstream file(path, std::ios::binary);
  file << o.str();
  if (!file.flush()) {
    std::cerr << "ergolift-baremetal-scene: cannot write " << path << "\n";
    return 1;
  }
  return 0;
}

double from_bits(std::uint64_t bits) {
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

// A line of the image's output:
//   tick K status S iterations I clamped C supervisor U tau B0 B1 ... (bit patterns, hex)
bool parse_tick(const std::string& line, int& k, TickResult& r) {
  std::istringstream in(line);
  std::string word[6];
  int status = 0, state = 0;
  in >> word[0] >> k >> word[1] >> status >> word[2] >> r.qp_iterations >> word[3] >>
      r.cycle.torques_clamped >> word[4] >> state >> word[5];
  if (!in || word[0] != "tick" || word[1] != "status" || word[2] != "iterations" ||
      word[3] != "clamped" || word[4] != "supervisor" || word[5] != "tau")
    return false;
  r.cycle.tick = static_cast<ergolift::control::TickStatus>(status);
  r.cycle.state = static_cast<ergolift::safety::SupervisorState>(state);
  for (int j = 0; j < kJoints; ++j) {
    std::string hex;
    if (!(in >> hex) || hex.size() != 16) return false;
    char* end = nullptr;
    r.tau(j) = from_bits(std::strtoull(hex.c_str(), &end, 16));
    if (*end != '\0') return false;
  }
  std::string rest;
  return !(in >> rest);
}

int compare(const std::string& path, double tolerance) {
  std::ifstream file(path);
  if (!file) {
    std::cerr << "ergolift-baremetal-scene: cannot read " << path << "\n";
    return 1;
  }
  const std::vector<TickResult> host = run_cycles(lists_of(standing_scene()));
  std::vector<TickResult> target(host.size());
  std::vector<bool> seen(host.size(), false);
  std::string line;
  while (std::getline(file, line)) {
    if (line.rfind("tick ", 0) != 0) continue;
    int k = -1;
    TickResult r;
    if (!parse_tick(line, k, r) || k < 0 || k >= kTicks || seen[static_cast<std::size_t>(k)]) {
      std::cerr << path << ": not a tick of the image: " << line << "\n";
      return 1;
    }
    target[static_cast<std::size_t>(k)] = r;
    seen[static_cast<std::size_t>(k)] = true;
  }
  bool ok = true;
  double max_abs = 0.0, max_rel = 0.0, max_tau = 0.0;
  int identical = 0, values = 0;
  for (int k = 0; k < kTicks; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    if (!seen[uk]) {
      std::cerr << path << ": tick " << k << " missing\n";
      return 1;
    }
    const TickResult &h = host[uk], &t = target[uk];
    if (h.cycle.tick != t.cycle.tick || h.cycle.state != t.cycle.state ||
        h.cycle.torques_clamped != t.cycle.torques_clamped || h.qp_iterations != t.qp_iterations) {
      std::cerr << "tick " << k << ": status " << int(t.cycle.tick) << " / " << int(h.cycle.tick)
                << ", supervisor " << int(t.cycle.state) << " / " << int(h.cycle.state) << ", clamped "
                << t.cycle.torques_clamped << " / " << h.cycle.torques_clamped << ", QP iterations "
                << t.qp_iterations << " / " << h.qp_iterations << " (target / host)\n";
      ok = false;
    }
    // Relative to the largest torque of the tick: a joint near zero torque carries the
    // absolute error of the others' sums, not a relative one of its own.
    const double scale = h.tau.cwiseAbs().maxCoeff();
    max_tau = std::max(max_tau, scale);
    for (int j = 0; j < kJoints; ++j) {
      const double d = std::abs(t.tau(j) - h.tau(j));
      if (!(d <= tolerance * scale)) ok = false;
      max_abs = std::max(max_abs, d);
      max_rel = std::max(max_rel, scale > 0.0 ? d / scale : d);
      identical += std::memcmp(&t.tau(j), &h.tau(j), sizeof(double)) == 0;
      ++values;
    }
  }
  std::cout << std::setprecision(3) << "bare-metal against host: " << kTicks << " ticks, " << values
            << " torques, " << identical << " bit for bit; largest difference " << max_abs
            << " N m, " << max_rel << " of the tick's largest torque (tolerance " << tolerance
            << "; largest torque " << max_tau << " N m)\n";
  if (!ok) std::cout << "bare-metal against host: FAILED\n";
  return ok ? 0 : 1;
}

int usage(std::ostream& out = std::cerr, int status = 2) {
  out << "usage: ergolift-baremetal-scene header FILE\n"
         "       ergolift-baremetal-scene compare FILE [--tolerance REL]\n"
         "header: writes the bare-metal image's scene (the paper scenario standing, ten ticks'\n"
         "inputs) to FILE; compare: checks the image's console output in FILE against the same\n"
         "cycles run here, to REL of the tick's largest torque (default 1e-9).\n";
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    return usage(std::cout, 0);
  }
  if (argc < 3) return usage();
  const std::string command = argv[1], path = argv[2];
  if (command == "header" && argc == 3) return write_header(path);
  if (command == "compare") {
    double tolerance = 1e-9;
    if (argc == 5 && std::string(argv[3]) == "--tolerance") {
      char* end = nullptr;
      tolerance = std::strtod(argv[4], &end);
      if (*end != '\0' || !(tolerance >= 0.0)) return usage();
    } else if (argc != 3) {
      return usage();
    }
    return compare(path, tolerance);
  }
  return usage();
}
