// Solve time of the dense QP solver at the size of the controller's QP on the paper scenario
// (CoupledSizes<gen::paper::Scenario>, the sizes of CollaborativeController<S>::Solver; the
// benchmark's name carries them: qp_<variables>x<equalities>x<inequalities>_...), over
// random sequences that change H, A, A_eq, g and the bounds by about 1 % per tick, as the
// controller's QP does.
//
//   bench_qp [--ticks N] [--repeats R] [--json] [benchmark options]
//
// Each benchmark runs N ticks (default 10000: 20 sequences of 500 ticks) and reports, per
// solve, the median, p99 and max wall time in microseconds (median_us, p99_us, max_us),
// the same for the thread's CPU time (cpu_*: excludes time the thread was preempted), the
// mean, p99 and max iteration count and the mean number of active inequality sides.
//
// Each tick's problem is then solved R − 1 more times (default R = 5) from the same start
// (warm: the previous tick's active set), and best_* is the distribution of the fastest of
// the R: the cost of each instance without the preemptions and interrupts of a shared,
// non-real-time machine, which otherwise decide the max (a solve there takes the same
// path, so a slow instance stays slow, but later repeats run on warm caches).
// --json is --benchmark_format=json.

#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/control/coupled_sizes.hpp"
#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/qp/dense_qp_solver.hpp"
#include "ergolift/test/random_qp.hpp"

namespace {

using PaperSizes = ergolift::control::CoupledSizes<ergolift::gen::paper::Scenario>;
constexpr int kN = PaperSizes::n_wrench;
constexpr int kNEq = PaperSizes::n_equalities;
constexpr int kNIneq = PaperSizes::n_inequalities;
constexpr int kTicksPerSequence = 500;
constexpr double kChangePerTick = 0.01;

int g_ticks = 20 * kTicksPerSequence;
int g_repeats = 5;

using Solver = ergolift::qp::DenseQpSolver<kN, kNEq, kNIneq>;
using Problem = ergolift::qp::Problem<kN, kNEq, kNIneq>;
using Result = ergolift::qp::Result<kN, kNEq, kNIneq>;
using ergolift::test::RandomQpSequence;

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds_of(std::chrono::steady_clock::time_point start,
                  std::chrono::steady_clock::time_point stop) {
  return std::chrono::duration<double>(stop - start).count();
}

// Value at quantile q of sorted values.
double quantile(const std::vector<double>& sorted, double q) {
  const auto index = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
  return sorted[std::min(index, sorted.size() - 1)];
}

void solve_sequences(benchmark::State& state, bool warm) {
  auto solver = std::make_unique<Solver>();
  auto problem = std::make_unique<Problem>();
  auto result = std::make_unique<Result>();
  std::vector<double> times_us;
  std::vector<double> cpu_us;
  std::vector<double> iteration_counts;
  std::vector<double> best_us;
  best_us.reserve(static_cast<std::size_t>(g_ticks));
  times_us.reserve(static_cast<std::size_t>(g_ticks));
  cpu_us.reserve(static_cast<std::size_t>(g_ticks));
  iteration_counts.reserve(static_cast<std::size_t>(g_ticks));
  long iterations = 0;
  int max_iterations = 0;
  long active = 0;
  int failures = 0;
  unsigned seed = 0;
  double slowest_us = 0.0;       // the slowest first solve,
  double slowest_best_us = 0.0;  // the fastest of its R solves
  int slowest_iterations = 0;
  auto start_set = std::make_unique<ergolift::qp::ActiveSet<kN, kNIneq>>();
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
    *start_set = result->active_set;
    const double cpu_start = thread_cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    const ergolift::qp::QpStatus status =
        warm ? solver->solve(*problem, *start_set, *result) : solver->solve(*problem, *result);
    const auto stop = std::chrono::steady_clock::now();
    cpu_us.push_back((thread_cpu_seconds() - cpu_start) * 1e6);
    const double first_us = seconds_of(start, stop) * 1e6;
    double best = first_us;
    for (int r = 1; r < g_repeats; ++r) {
      const auto again = std::chrono::steady_clock::now();
      warm ? solver->solve(*problem, *start_set, *result) : solver->solve(*problem, *result);
      best = std::min(best, seconds_of(again, std::chrono::steady_clock::now()) * 1e6);
    }
    best_us.push_back(best);
    if (first_us > slowest_us) {
      slowest_us = first_us;
      slowest_best_us = best;
      slowest_iterations = result->iterations;
    }
    iteration_counts.push_back(result->iterations);
    benchmark::DoNotOptimize(result->x.data());
    state.SetIterationTime(first_us * 1e-6);
    times_us.push_back(first_us);
    iterations += result->iterations;
    max_iterations = std::max(max_iterations, result->iterations);
    active += result->active_set.size();
    failures += status != ergolift::qp::QpStatus::optimal;
  }
  std::sort(times_us.begin(), times_us.end());
  std::sort(cpu_us.begin(), cpu_us.end());
  std::sort(iteration_counts.begin(), iteration_counts.end());
  std::sort(best_us.begin(), best_us.end());
  const double count = static_cast<double>(times_us.size());
  state.counters["solves"] = count;
  state.counters["median_us"] = quantile(times_us, 0.5);
  state.counters["p99_us"] = quantile(times_us, 0.99);
  state.counters["max_us"] = times_us.back();
  state.counters["max_over_median"] = times_us.back() / quantile(times_us, 0.5);
  state.counters["cpu_median_us"] = quantile(cpu_us, 0.5);
  state.counters["cpu_p99_us"] = quantile(cpu_us, 0.99);
  state.counters["cpu_max_us"] = cpu_us.back();
  state.counters["best_median_us"] = quantile(best_us, 0.5);
  state.counters["best_p99_us"] = quantile(best_us, 0.99);
  state.counters["best_max_us"] = best_us.back();
  state.counters["best_max_over_median"] = best_us.back() / quantile(best_us, 0.5);
  // Whether the max is the instance or the machine: the slowest first solve's own best.
  state.counters["slowest_best_us"] = slowest_best_us;
  state.counters["slowest_iterations"] = slowest_iterations;
  state.counters["iterations_p99"] = quantile(iteration_counts, 0.99);
  state.counters["iterations_mean"] = static_cast<double>(iterations) / count;
  state.counters["iterations_max"] = max_iterations;
  state.counters["active_mean"] = static_cast<double>(active) / count;
  state.counters["not_optimal"] = failures;
}

}  // namespace

int main(int argc, char** argv) {
  // Own options first: --ticks N, --repeats R and the --json alias.
  std::vector<char*> args;
  static char json_flag[] = "--benchmark_format=json";
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) {
      args.push_back(json_flag);
    } else if (std::strcmp(argv[i], "--ticks") == 0 && i + 1 < argc) {
      g_ticks = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) {
      g_repeats = std::max(1, std::atoi(argv[++i]));
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  const std::string name = "qp_" + std::to_string(kN) + "x" + std::to_string(kNEq) + "x" +
                           std::to_string(kNIneq) + "_matrices_change_1pct";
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
