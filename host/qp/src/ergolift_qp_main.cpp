// ergolift-qp: solves one QP instance dumped in the text format of README.md and prints
// the status, objective, iterations, KKT residuals, active set and solution. A problem the
// dual method cannot answer alone (a Hessian tiny against the data) gets proximal steps
// (ProximalQpSolver); the "proximal" line says how many.
//
// Exit status: 0 optimal, 1 the solver reported another status, 2 bad arguments or file.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "ergolift/qp/proximal_qp_solver.hpp"
#include "ergolift/qp_file/problem_file.hpp"

namespace {

constexpr int D = Eigen::Dynamic;

void usage(std::FILE* out = stderr) {
  std::fprintf(out,
               "usage: ergolift-qp FILE [--max-iterations K]\n"
               "Solves the QP instance in FILE (format: host/qp/README.md) and prints the result.\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  int max_iterations = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      usage(stdout);
      return 0;
    }
    if (arg == "--max-iterations") {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "ergolift-qp: --max-iterations needs a value\n");
        return 2;
      }
      char* end = nullptr;
      const long v = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || v < 0 || v > 1000000) {
        std::fprintf(stderr, "ergolift-qp: --max-iterations: expected a non-negative integer, got '%s'\n",
                     argv[i]);
        return 2;
      }
      max_iterations = static_cast<int>(v);
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "ergolift-qp: unknown option '%s'\n", arg.c_str());
      usage();
      return 2;
    } else if (path.empty()) {
      path = arg;
    } else {
      std::fprintf(stderr, "ergolift-qp: more than one file given ('%s')\n", arg.c_str());
      return 2;
    }
  }
  if (path.empty()) {
    usage();
    return 2;
  }

  ergolift::qp_file::DynamicProblem problem;
  std::string error;
  if (!ergolift::qp_file::read_problem(path, problem, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  const int n = problem.num_variables();
  const int n_eq = problem.num_equalities();
  const int n_ineq = problem.num_inequalities();
  ergolift::qp::ProximalQpSolver<D, D, D> solver(n, n_eq, n_ineq);
  if (max_iterations >= 0) solver.settings().max_iterations = max_iterations;
  ergolift::qp::Result<D, D, D> result;
  result.resize(n, n_eq, n_ineq);
  const ergolift::qp::QpStatus status = solver.solve(problem, result);

  std::printf("file        %s\n", path.c_str());
  std::printf("sizes       n %d  n_eq %d  n_ineq %d\n", n, n_eq, n_ineq);
  std::printf("status      %s (%d)\n", ergolift::qp::to_string(status), static_cast<int>(status));
  if (status == ergolift::qp::QpStatus::invalid_input)
    std::fprintf(stderr, "%s: invalid input: %s\n", path.c_str(),
                 ergolift::qp_file::invalid_input_reason(problem).c_str());
  std::printf("objective   %.17g\n", result.objective);
  std::printf("iterations  %d\n", result.iterations);
  if (solver.proximal_steps() == 0) {
    std::printf("proximal    none\n");
  } else {
    std::printf("proximal    %d steps, rho %.3e\n", solver.proximal_steps(), solver.rho());
  }
  std::printf("kkt         stationarity %.3e  primal %.3e  dual %.3e  complementarity %.3e\n",
              result.kkt.stationarity, result.kkt.primal_feasibility, result.kkt.dual_feasibility,
              result.kkt.complementarity);
  std::printf("active      %d:", result.active_set.size());
  for (int i = 0; i < n_ineq; ++i) {
    if (result.active_set.rows(i) != 0) {
      std::printf(" row %d %s", i, result.active_set.rows(i) < 0 ? "lower" : "upper");
    }
  }
  for (int k = 0; k < n; ++k) {
    if (result.active_set.bounds(k) != 0) {
      std::printf(" x %d %s", k, result.active_set.bounds(k) < 0 ? "lower" : "upper");
    }
  }
  std::printf("\nx          ");
  for (int k = 0; k < n; ++k) std::printf(" %.17g", result.x(k));
  std::printf("\n");
  return status == ergolift::qp::QpStatus::optimal ? 0 : 1;
}
