// bench_planner: the posture planner on the paper scenario.
//   bench_planner [--heights N] [--json] [benchmark options]
// Cases: one posture from the nominal start (cold), one posture warm-started from the
// neighbouring height of an N-height sweep over [0.35, 0.75] m (warm), the whole sweep
// (`start`: 0 both ends, the default; 1 warm and cold at every height; 2 continuation), and
// one evaluation of every value and gradient. The solving cases run twice: with the reduced
// problem first (`reduced:1`, the default planner) and with the full problem alone
// (`reduced:0`, PlannerSettings::reduced = false), the peer for the ratio. Counters: CPU time per posture (cpu_ms), the
// costs, the worst constraint residual (checked outside NLopt), evaluations and failures.
// --json is --benchmark_format=json.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/planner/sweep.hpp"

namespace {

using Planner = ergolift::planner::PosturePlanner<ergolift::gen::paper::Scenario>;
int g_heights = 10;

Planner make_planner(bool reduced = true) {
  ergolift::planner::PlannerSettings settings;
  settings.reduced = reduced;
  return Planner(ergolift::scenario::load_scenario(std::string(ERGOLIFT_SOURCE_DIR) +
                                                  "/models/scenarios/paper.yaml"),
                 settings);
}

std::vector<double> heights() {
  std::vector<double> h;
  for (int k = 0; k < g_heights; ++k)
    h.push_back(g_heights == 1 ? 0.35 : 0.35 + 0.4 * k / (g_heights - 1));
  return h;
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Tally {
  double cpu = 0, cost = 0, residual = 0, evaluations = 0, failures = 0, n = 0;
  std::vector<double> cpu_each;
  void add(const ergolift::planner::PostureResult& r, double cpu_s) {
    cpu += cpu_s;
    cpu_each.push_back(cpu_s);
    cost += r.cost;
    residual = std::max(residual, r.residual.value);
    evaluations += r.evaluations;
    failures += !r.feasible;
    n += 1;
  }
  void report(benchmark::State& state) const {
    state.counters["cpu_ms"] = 1e3 * cpu / n;
    std::vector<double> sorted = cpu_each;
    std::sort(sorted.begin(), sorted.end());
    state.counters["cpu_ms_median"] = 1e3 * sorted[sorted.size() / 2];
    state.counters["cpu_ms_max"] = 1e3 * sorted.back();
    state.counters["cost_mean"] = cost / n;
    state.counters["residual_max"] = residual;
    state.counters["evaluations_mean"] = evaluations / n;
    state.counters["failures"] = failures;
  }
};

void BM_ColdPosture(benchmark::State& state) {
  Planner planner = make_planner(state.range(1) != 0);
  const double h = 0.35 + 0.4 * static_cast<double>(state.range(0)) / 100.0;
  Tally t;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const auto r = planner.solve(h);
    t.add(r, cpu_seconds() - c0);
  }
  t.report(state);
}
BENCHMARK(BM_ColdPosture)
    ->ArgNames({"height_pct", "reduced"})
    ->ArgsProduct({{0, 50, 100}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

void BM_WarmPosture(benchmark::State& state) {
  Planner planner = make_planner(state.range(0) != 0);
  const std::vector<double> h = heights();
  // The sweep's solutions as warm starts: height k + 1 from the solution at height k.
  std::vector<Eigen::VectorXd> starts;
  for (const auto& p : ergolift::planner::sweep(planner, h)) starts.push_back(p.result.x);
  Tally t;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t from = k % (starts.size() - 1);
    const double c0 = cpu_seconds();
    const auto r = planner.solve(h[from + 1], &starts[from]);
    t.add(r, cpu_seconds() - c0);
    ++k;
  }
  t.report(state);
}
BENCHMARK(BM_WarmPosture)->ArgName("reduced")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(9);

void BM_Sweep(benchmark::State& state) {
  Planner planner = make_planner(state.range(0) != 0);
  const auto start = static_cast<ergolift::planner::SweepStart>(state.range(1));
  const std::vector<double> h = heights();
  Tally t;  // its CPU counters per sweep, its other counters per posture
  std::vector<double> sweep_cpu;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const auto postures = ergolift::planner::sweep(planner, h, {}, start);
    sweep_cpu.push_back(cpu_seconds() - c0);
    for (const auto& p : postures) t.add(p.result, 0.0);
  }
  t.cpu_each = sweep_cpu;
  t.report(state);
  double cpu = 0.0;
  for (double c : sweep_cpu) cpu += c;
  state.counters["cpu_ms"] = 1e3 * cpu / static_cast<double>(sweep_cpu.size());
  state.counters["heights"] = g_heights;
}
BENCHMARK(BM_Sweep)
    ->ArgNames({"reduced", "start"})  // start: 0 both ends, 1 warm and cold, 2 continuation
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_Evaluate(benchmark::State& state) {
  Planner planner = make_planner();
  planner.set_height(0.55);
  Eigen::VectorXd x = planner.nominal_start();
  for (auto _ : state) {
    x(7) += 1e-9;  // defeat the cache
    planner.evaluate_at(x);
    benchmark::DoNotOptimize(planner.cost_gradient().data());
  }
}
BENCHMARK(BM_Evaluate)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  static char json_flag[] = "--benchmark_format=json";
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) {
      args.push_back(json_flag);
    } else if (std::strcmp(argv[i], "--heights") == 0 && i + 1 < argc) {
      g_heights = std::max(2, std::atoi(argv[++i]));
    } else {
      args.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
