#include "ergolift/planner/run_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/planner/sweep.hpp"

namespace ergolift::planner {
namespace {

using Kernels = gen::paper::Scenario;

struct Options {
  std::string scenario = ERGOLIFT_DEFAULT_SCENARIO;
  std::string heights;
  std::string out;
  bool json = false;
  double robot_standoff = PlannerSettings{}.robot_standoff;
  double human_standoff = PlannerSettings{}.human_standoff;
  SweepStart start = SweepStart::both_ends;
};

double parse_number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw ergolift::InputError(option + ": '" + text + "' is not a finite number");
  return v;
}

// FROM:TO:N (N heights, evenly spaced, both ends included) or a single height.
std::vector<double> parse_heights(const std::string& text) {
  const auto a = text.find(':');
  if (a == std::string::npos) {
    const double h = parse_number("--heights", text);
    if (!(h > 0.0))
      throw ergolift::InputError("--heights: '" + text + "': the box's height must be above the ground");
    return {h};
  }
  const auto b = text.find(':', a + 1);
  if (b == std::string::npos)
    throw ergolift::InputError("--heights: '" + text + "' is not FROM:TO:N");
  const double from = parse_number("--heights", text.substr(0, a));
  const double to = parse_number("--heights", text.substr(a + 1, b - a - 1));
  const std::string n_text = text.substr(b + 1);
  char* end = nullptr;
  const long n = std::strtol(n_text.c_str(), &end, 10);
  if (n_text.empty() || *end != '\0' || n < 1 || n > 1000)
    throw ergolift::InputError("--heights: N = '" + n_text + "' is not a count from 1 to 1000");
  if (n == 1 && from != to)
    throw ergolift::InputError("--heights: '" + text + "': one height needs FROM = TO");
  // The references files the simulator and the robot read rise evenly (references.cpp).
  if (n > 1 && !(from < to))
    throw ergolift::InputError("--heights: '" + text + "': FROM must be below TO (the heights rise)");
  if (!(from > 0.0))
    throw ergolift::InputError("--heights: '" + text + "': the box's height must be above the ground");
  std::vector<double> h;
  for (long k = 0; k < n; ++k) h.push_back(n == 1 ? from : from + (to - from) * k / (n - 1));
  return h;
}

constexpr const char* kUsage =
    "usage: plan [--scenario FILE] [--heights FROM:TO:N] [--continuation | --cold-restarts] --out FILE "
    "[--json]";

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw ergolift::InputError(arg + ": missing value");
      return argv[++i];
    };
    if (arg == "--scenario") o.scenario = value();
    else if (arg == "--heights") o.heights = value();
    else if (arg == "--out" || arg == "-o") o.out = value();
    else if (arg == "--json") o.json = true;
    else if (arg == "--continuation") o.start = SweepStart::continuation;
    else if (arg == "--cold-restarts") o.start = SweepStart::warm_and_cold;
    else if (arg == "--robot-standoff") o.robot_standoff = parse_number(arg, value());
    else if (arg == "--human-standoff") o.human_standoff = parse_number(arg, value());
    else throw ergolift::InputError(arg + ": unknown option (" + std::string(kUsage) + ")");
  }
  if (o.out.empty()) throw ergolift::InputError("--out: missing (the references file to write)");
  return o;
}

// The last gate before the file: where a posture holds a value that is not finite, which
// (its name and height); "" when every value is. NaN passes comparisons with a tolerance.
std::string first_non_finite(const std::vector<Posture>& postures) {
  for (const Posture& p : postures) {
    auto at = [&](const std::string& what) {
      char h[32];
      std::snprintf(h, sizeof h, "%.4f", p.result.height);
      return "height " + std::string(h) + " m: " + what + " is not finite";
    };
    if (!std::isfinite(p.result.cost)) return at("the cost");
    if (!std::isfinite(p.result.residual.value)) return at("the residual");
    if (!p.X_IB_robot.matrix().allFinite()) return at("the robot's base pose");
    if (!p.X_IB_human.matrix().allFinite()) return at("the person's base pose");
    if (!p.X_box.matrix().allFinite()) return at("the box's pose");
    const std::pair<const char*, const std::vector<double>*> lists[] = {
        {"s_robot", &p.s_robot}, {"s_human", &p.s_human}, {"tau_robot", &p.tau_robot}, {"tau_human", &p.tau_human}};
    for (const auto& [name, values] : lists)
      for (std::size_t j = 0; j < values->size(); ++j)
        if (!std::isfinite((*values)[j])) return at(std::string(name) + "[" + std::to_string(j) + "]");
    for (std::size_t k = 0; k < p.wrench.size(); ++k)
      if (!p.wrench[k].allFinite()) return at("wrench " + std::to_string(k));
  }
  return "";
}

// The kernels are compiled from one scenario: a file whose agents drive other joints or
// whose contacts name frames the kernels do not have would be planned with the compiled ones,
// without a word. Names and order must agree.
template <class Model>
void check_agent(const scenario::Scenario& s, const char* agent) {
  const scenario::AgentSpec* a = s.find_agent(agent);
  if (!a) throw ergolift::InputError(s.path + ": agents." + agent + ": missing, and this program's kernels have it");
  const std::string field = s.path + ": agents." + agent + ".driven_joints";
  if (a->driven_joints.size() != Model::joint_names.size())
    throw ergolift::InputError(field + ": " + std::to_string(a->driven_joints.size()) + " joints where this program's kernels have " +
                               std::to_string(Model::joint_names.size()));
  for (std::size_t j = 0; j < a->driven_joints.size(); ++j)
    if (a->driven_joints[j] != Model::joint_names[j])
      throw ergolift::InputError(field + "[" + std::to_string(j) + "]: '" + a->driven_joints[j] +
                                 "' where this program's kernels have '" + std::string(Model::joint_names[j]) + "'");
  for (std::size_t c = 0; c < s.contacts.size(); ++c) {
    const scenario::Contact& k = s.contacts[c];
    auto known = [](const std::string& frame) {
      return std::find(Model::frame_names.begin(), Model::frame_names.end(), frame) != Model::frame_names.end();
    };
    if (k.agent == agent && !known(k.frame))
      throw ergolift::InputError(s.path + ": contacts[" + std::to_string(c) + "].frame: '" + k.frame +
                                 "' is not a frame of this program's " + agent + " kernels");
    if (k.other_agent == agent && !known(k.other_frame))
      throw ergolift::InputError(s.path + ": contacts[" + std::to_string(c) + "].other_frame: '" + k.other_frame +
                                 "' is not a frame of this program's " + agent + " kernels");
  }
}

void check_matches_kernels(const scenario::Scenario& s) {
  check_agent<Kernels::Robot>(s, "robot");
  check_agent<Kernels::Human>(s, "human");
  check_agent<Kernels::Object>(s, "object");
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

int run_plan(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << kUsage << "\n";
      return 0;
    }
  Options o;
  std::vector<double> heights;
  scenario::Scenario scenario;
  try {
    o = parse(argc, argv);
    scenario = scenario::load_scenario(o.scenario);
    if (scenario.name != Kernels::name)
      throw ergolift::InputError(o.scenario + ": name: '" + scenario.name +
                                "' where this program's kernels are for '" +
                                std::string(Kernels::name) + "'");
    check_matches_kernels(scenario);
    if (o.heights.empty()) {
      heights = scenario.parameters.at("reference_heights");
      if (heights.empty())
        throw ergolift::InputError(o.scenario + ": parameters.reference_heights: empty");
    } else {
      heights = parse_heights(o.heights);
    }
  } catch (const std::exception& e) {
    std::cerr << "ergolift plan: " << e.what() << "\n";
    return 2;
  }
  std::ostream& log = o.json ? std::cerr : std::cout;
  try {
    PlannerSettings settings;
    settings.robot_standoff = o.robot_standoff;
    settings.human_standoff = o.human_standoff;
    PosturePlanner<Kernels> planner(scenario, settings);
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<Posture> postures =
        sweep(planner, heights, [&](int k, const PostureResult& r) {
          char line[512];
          std::snprintf(line, sizeof line,
                        "height %d/%zu %.4f m: %s (%s), cost %.6g, |tau_robot| %.4g N m, "
                        "|tau_human| %.4g N m, residual %.2g %s, %.1f ms",
                        k + 1, heights.size(), r.height, r.feasible ? "ok" : "INFEASIBLE",
                        r.stage.c_str(), r.cost, r.torque_norm_robot, r.torque_norm_human,
                        r.residual.value, r.residual.unit.empty() ? "" : r.residual.unit.c_str(),
                        1e3 * r.seconds);
          log << line << std::endl;
        }, o.start);
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const PostureResult& last = postures.back().result;
    if (!last.feasible) {
      std::cerr << "ergolift plan: " << o.scenario << ": " << last.message
                << "; no references written\n";
      return 1;
    }
    if (const std::string bad = first_non_finite(postures); !bad.empty()) {
      std::cerr << "ergolift plan: " << o.scenario << ": " << bad << "; no references written\n";
      return 1;
    }
    write_references<Kernels>(o.out, o.scenario, planner.settings(), postures);
    if (o.json) {
      std::cout << "{\"scenario\": " << json_string(std::string(Kernels::name))
                << ", \"out\": " << json_string(o.out) << ", \"seconds\": " << total
                << ", \"postures\": [";
      for (std::size_t k = 0; k < postures.size(); ++k) {
        const PostureResult& r = postures[k].result;
        std::cout << (k ? ", " : "") << "{\"height\": " << r.height << ", \"stage\": "
                  << json_string(r.stage) << ", \"cost\": " << r.cost
                  << ", \"torque_norm_robot\": " << r.torque_norm_robot
                  << ", \"torque_norm_human\": " << r.torque_norm_human
                  << ", \"residual\": " << r.residual.value
                  << ", \"residual_constraint\": " << json_string(r.residual.constraint)
                  << ", \"evaluations\": " << r.evaluations << ", \"seconds\": " << r.seconds << "}";
      }
      std::cout << "]}\n";
    } else {
      log << "wrote " << postures.size() << " postures to " << o.out << " in " << total << " s\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "ergolift plan: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace ergolift::planner
