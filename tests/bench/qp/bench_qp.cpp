// Solve time of the dense QP solver at the paper's size (48 variables, 32 equalities,
// 150 inequality rows), over random sequences that change H, A, A_eq, g and the bounds by
// about 1 % per tick, as the controller's QP does.
//
//   bench_qp [--ticks N] [--json] [benchmark options]
//
// Each benchmark runs N timed solves (default 10000: 20 sequences of 500 ticks) and reports,
// per solve, the median, p99 and max time in microseconds, the mean and max iteration count
// and the mean number of active inequality sides. --json is --benchmark_format=json.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/qp/dense_qp_solver.hpp"
#include "ergolift/test/random_qp.hpp"

namespace {

constexpr int kN = 48;
constexpr int kNEq = 32;
constexpr int kNIneq = 150;
constexpr int kTicksPerSequence = 500;
constexpr double kChangePerTick = 0.01;

int g_ticks = 20 * kTicksPerSequence;

using Solver = ergolift::qp::DenseQpSolver<kN, kNEq, kNIneq>;
using Problem = ergolift::qp::Problem<kN, kNEq, kNIneq>;
using Result = ergolift::qp::Result<kN, kNEq, kNIneq>;
using ergolift::test::RandomQpSequence;

void solve_sequences(benchmark::State& state, bool warm) {
  auto solver = std::make_unique<Solver>();
  auto problem = std::make_unique<Problem>();
  auto result = std::make_unique<Result>();
  std::vector<double> times_us;
  times_us.reserve(static_cast<std::size_t>(g_ticks));
  long iterations = 0;
  int max_iterations = 0;
  long active = 0;
  int failures = 0;
  unsigned seed = 0;
  std::unique_ptr<RandomQpSequence<kN, kNEq, kNIneq>> sequence;
  int tick = 0;
  for (auto _ : state) {
    if (tick % kTicksPerSequence == 0) {
      // A new sequence; its first solve is cold and not timed.
      sequence = std::make_unique<RandomQpSequence<kN, kNEq, kNIneq>>(1000 + seed++);
      sequence->get(*problem);
      solver->solve(*problem, *result);
    }
    ++tick;
    sequence->advance(kChangePerTick);
    sequence->get(*problem);
    const auto start = std::chrono::steady_clock::now();
    const ergolift::qp::QpStatus status =
        warm ? solver->solve(*problem, result->active_set, *result) : solver->solve(*problem, *result);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(result->x.data());
    const double seconds = std::chrono::duration<double>(stop - start).count();
    state.SetIterationTime(seconds);
    times_us.push_back(seconds * 1e6);
    iterations += result->iterations;
    max_iterations = std::max(max_iterations, result->iterations);
    active += result->active_set.size();
    failures += status != ergolift::qp::QpStatus::optimal;
  }
  std::vector<double> sorted = times_us;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double q) {
    const auto index = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
    return sorted[std::min(index, sorted.size() - 1)];
  };
  const double count = static_cast<double>(times_us.size());
  state.counters["solves"] = count;
  state.counters["median_us"] = at(0.5);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = sorted.back();
  state.counters["max_over_median"] = sorted.back() / at(0.5);
  state.counters["iterations_mean"] = static_cast<double>(iterations) / count;
  state.counters["iterations_max"] = max_iterations;
  state.counters["active_mean"] = static_cast<double>(active) / count;
  state.counters["not_optimal"] = failures;
}

}  // namespace

int main(int argc, char** argv) {
  // Own options first: --ticks N and the --json alias.
  std::vector<char*> args;
  static char json_flag[] = "--benchmark_format=json";
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) {
      args.push_back(json_flag);
    } else if (std::strcmp(argv[i], "--ticks") == 0 && i + 1 < argc) {
      g_ticks = std::max(1, std::atoi(argv[++i]));
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  const std::string name = "qp_48x32x150_matrices_change_1pct";
  benchmark::RegisterBenchmark((name + "/cold").c_str(),
                               [](benchmark::State& s) { solve_sequences(s, false); })
      ->UseManualTime()
      ->Iterations(g_ticks)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark((name + "/warm").c_str(),
                               [](benchmark::State& s) { solve_sequences(s, true); })
      ->UseManualTime()
      ->Iterations(g_ticks)
      ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
