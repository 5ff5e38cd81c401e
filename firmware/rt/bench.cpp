// Runs the controller's tick on synthetic inputs — a standing robot and person holding the
// box, the person swaying so that every matrix changes every tick — and prints the compute
// time per tick (p50, p99, p99.9, max) in wall time and in the thread's CPU time, the split
// of the wall time between the dynamics kernels, the assembly of the QP and the QP solve,
// the QP iterations, and the heap allocations per tick.
#include "bench.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include ERGOLIFT_RT_CONTROLLER_HEADER  // first: the controller is compiled once, in its library
#include "ergolift/config/controller_config.hpp"
#include "ergolift/scenario/parameters.hpp"
#include "ergolift/scenario/references.hpp"
#include "ergolift/config/standing_scene.hpp"
#include "ergolift/heap_counter.hpp"

namespace ergolift::rt {
namespace {

using S = ERGOLIFT_RT_SCENARIO_TYPE;

std::uint64_t clock_ns(clockid_t clock) noexcept {
  timespec ts;
  clock_gettime(clock, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000000ull + static_cast<std::uint64_t>(ts.tv_nsec);
}
std::uint64_t monotonic_ns() noexcept { return clock_ns(CLOCK_MONOTONIC); }
// The thread's CPU time: leaves out the time the thread was preempted, which on a shared,
// non-real-time machine makes most of the wall-time tail.
std::uint64_t thread_cpu_ns() noexcept { return clock_ns(CLOCK_THREAD_CPUTIME_ID); }

struct Distribution {
  double p50, p99, p999, max, mean;
};

Distribution distribution(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))]; };
  double sum = 0.0;
  for (double x : v) sum += x;
  return {at(0.5), at(0.99), at(0.999), v.back(), sum / v.size()};
}

constexpr long kMaxTicks = 10'000'000;

struct Options {
  std::string parameters;  // empty: the generated scenario's
  std::string references;
  long ticks = 20000;
  bool json = false;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--parameters") {
      const char* v = value();
      if (!v) return false;
      o.parameters = v;
    } else if (a == "--references") {
      const char* v = value();
      if (!v) return false;
      o.references = v;
    } else if (a == "--ticks") {
      const char* v = value();
      char* end = nullptr;
      o.ticks = v ? std::strtol(v, &end, 10) : 0;
      // Six timings of 8 bytes a tick are kept for the distributions: 10^7 ticks are 480 MB.
      if (!v || *end != '\0' || o.ticks < 1 || o.ticks > kMaxTicks) {
        std::cerr << "ergolift-rt bench: --ticks: expected an integer from 1 to " << kMaxTicks << ", got '"
                  << (v ? v : "") << "'\n";
        return false;
      }
    } else if (a == "--json") {
      o.json = true;
    } else {
      std::cerr << "ergolift-rt bench: unknown option '" << a << "'\n";
      return false;
    }
  }
  return true;
}

// The controller, configured and active, on its standing scene: the scene's own posture, or
// the first of a references file's (whose postures it then follows).
struct Setup {
  std::unique_ptr<control::CollaborativeController<S>> controller;
  std::unique_ptr<config::StandingScene<S>> scene;
};

bool set_up(const std::string& parameters_file, const std::string& references, Setup& setup) {
  setup.controller = std::make_unique<control::CollaborativeController<S>>();
  try {
    const scenario::ParameterSet set =
        parameters_file.empty() ? config::generated_parameters<S>()
                                : scenario::read_parameters_file(parameters_file, config::generated_parameters<S>());
    const std::string source = parameters_file.empty() ? "(compiled-in parameters)" : parameters_file;
    const auto parameters = config::controller_parameters<S>(set, source, source + ": ");
    const auto human_arms = config::find_arm_joints<S, typename S::Human>(control::Agent::human);
    if (references.empty()) {
      setup.scene = std::make_unique<config::StandingScene<S>>(config::StandingScene<S>::make(
          parameters, config::find_arm_joints<S, typename S::Robot>(control::Agent::robot), human_arms, 0.55));
    } else {
      // The robot stands in the file's first posture, where its references start: any other
      // posture would ask the postural task for a jump no QP can follow.
      const std::vector<std::string_view> names(S::Robot::joint_names.begin(), S::Robot::joint_names.end());
      const std::vector<Eigen::VectorXd> postures = scenario::read_robot_postures(references, names, S::name);
      auto with_postures = parameters;
      config::set_postures(with_postures, postures, references);
      setup.scene = std::make_unique<config::StandingScene<S>>(
          config::StandingScene<S>::at_posture(with_postures, with_postures.postures[0], human_arms));
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return false;
  }
  if (setup.controller->configure(setup.scene->parameters, monotonic_ns) != control::ControllerStatus::ok ||
      setup.controller->activate(setup.scene->inputs) != control::ControllerStatus::ok) {
    std::cerr << "error: the controller rejected the scenario's parameters or the scene\n";
    return false;
  }
  return true;
}

// Per tick, in microseconds: wall time, thread CPU time and the split; the QP's iterations.
struct Samples {
  std::vector<double> total, total_cpu, dynamics, assembly, qp, iterations;
  long failed = 0;
  std::uint64_t allocations = 0;
};

Samples sample_ticks(Setup& setup, long ticks) {
  Samples s;
  for (auto* v : {&s.total, &s.total_cpu, &s.dynamics, &s.assembly, &s.qp, &s.iterations})
    v->reserve(static_cast<std::size_t>(ticks));
  auto in = setup.scene->inputs;
  typename control::CollaborativeController<S>::Outputs out;
  for (long k = 0; k < ticks; ++k) {
    setup.scene->sway(1e-3 * static_cast<double>(k), in);
    const HeapCounter counter;
    const std::uint64_t cpu_start = thread_cpu_ns();
    setup.controller->tick(in, out);
    s.total_cpu.push_back(1e-3 * static_cast<double>(thread_cpu_ns() - cpu_start));
    s.allocations += counter.allocations();
    s.failed += out.status != control::TickStatus::ok;
    s.total.push_back(1e-3 * out.timings.total_ns);
    s.dynamics.push_back(1e-3 * out.timings.dynamics_ns);
    s.assembly.push_back(1e-3 * out.timings.assembly_ns);
    s.qp.push_back(1e-3 * out.timings.qp_ns);
    s.iterations.push_back(out.qp_iterations);
  }
  return s;
}

}  // namespace

bool time_ticks(long ticks, TickTiming& timing) {
  Setup setup;
  if (!set_up("", "", setup)) return false;
  const Samples s = sample_ticks(setup, ticks);
  const Distribution t = distribution(s.total);
  timing = {ticks, s.failed, t.p50, t.p99, t.max,
            static_cast<double>(s.allocations) / static_cast<double>(ticks)};
  return true;
}

int run_bench(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << "usage: ergolift-rt bench [--parameters FILE] [--references FILE] [--ticks N] [--json]\n"
                   "  times the controller's tick on a standing scene (N ticks, default 20000, at most "
                << kMaxTicks << ");\n"
                   "  with --references, the robot stands in the file's first posture and follows its postures\n"
                   "  exit status: 0 every tick ok, 1 bad scenario or files, 2 bad arguments, 3 a tick failed\n";
      return 0;
    }
  Options o;
  if (!parse(argc, argv, o)) return 2;
  Setup setup;
  if (!set_up(o.parameters, o.references, setup)) return 1;
  const Samples samples = sample_ticks(setup, o.ticks);
  const std::vector<double>&total = samples.total, &total_cpu = samples.total_cpu, &dynamics = samples.dynamics,
                            &assembly = samples.assembly, &qp = samples.qp, &iterations = samples.iterations;
  const long failed = samples.failed;
  const std::uint64_t allocations = samples.allocations;
  const Distribution t = distribution(total), tc = distribution(total_cpu),
                     d = distribution(dynamics),
                     a = distribution(assembly), q = distribution(qp),
                     it = distribution(iterations);
  const double allocations_per_tick = static_cast<double>(allocations) / static_cast<double>(o.ticks);
  using Sizes = control::CoupledSizes<S>;
  if (o.json) {
    auto obj = [](const Distribution& x) {
      std::ostringstream s;
      s << "{\"p50\": " << x.p50 << ", \"p99\": " << x.p99 << ", \"p99_9\": " << x.p999
        << ", \"max\": " << x.max << ", \"mean\": " << x.mean << "}";
      return s.str();
    };
    std::cout << "{\"scenario\": \"" << S::name << "\", \"ticks\": " << o.ticks
              << ", \"qp\": {\"variables\": " << Sizes::n_wrench << ", \"equalities\": "
              << Sizes::n_equalities << ", \"inequalities\": " << Sizes::n_inequalities << "}"
              << ", \"unit\": \"us\", \"total\": " << obj(t)
              << ", \"total_thread_cpu\": " << obj(tc) << ", \"dynamics\": " << obj(d)
              << ", \"assembly\": " << obj(a) << ", \"qp_solve\": " << obj(q)
              << ", \"qp_iterations\": " << obj(it) << ", \"failed_ticks\": " << failed
              << ", \"heap_allocations_per_tick\": " << allocations_per_tick << "}\n";
  } else {
    std::cout << "ergolift-rt bench: scenario " << S::name << ", " << o.ticks << " ticks, QP "
              << Sizes::n_wrench << " variables, " << Sizes::n_equalities << " equalities, "
              << Sizes::n_inequalities << " inequalities\n"
              << std::fixed << std::setprecision(1)
              << "  compute per tick (us)      p50     p99   p99.9     max    mean\n";
    auto row = [](const char* name, const Distribution& x) {
      std::cout << "  " << std::left << std::setw(22) << name << std::right << std::setw(8) << x.p50
                << std::setw(8) << x.p99 << std::setw(8) << x.p999 << std::setw(8) << x.max
                << std::setw(8) << x.mean << "\n";
    };
    row("total", t);
    row("total, thread CPU", tc);
    row("  kinematics+dynamics", d);
    row("  assembly", a);
    row("  QP solve", q);
    row("QP iterations", it);
    std::cout << "  failed ticks " << failed << ", heap allocations per tick "
              << allocations_per_tick << "\n";
  }
  return failed == 0 ? 0 : 3;
}

}  // namespace ergolift::rt
