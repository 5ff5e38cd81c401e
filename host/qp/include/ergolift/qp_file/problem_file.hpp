#pragma once
// Reading and writing one QP instance (ergolift::qp::Problem) as a text file.
// The format is documented in host/qp/README.md. Host side only: this allocates.

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Core>

#include "ergolift/qp/problem.hpp"

namespace ergolift::qp_file {

using DynamicProblem = qp::Problem<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>;

// Parses `text` (named `name` in messages). On failure returns false and sets `error` to one
// line "name:line: what was expected, got 'token'".
bool parse_problem(const std::string& text, const std::string& name, DynamicProblem& problem,
                   std::string& error);

// Reads the file at `path`; errors as parse_problem (or "path: cannot open").
bool read_problem(const std::string& path, DynamicProblem& problem, std::string& error);

// Why the solver refuses `problem` as invalid_input (dense_qp_solver.hpp's requirements), in
// words naming the first offending entry: "H(2, 3) is nan", "l(4) = 2 is above u(4) = 1",
// "H is not symmetric: H(0, 1) = 1 but H(1, 0) = 2". The last requirement, H positive
// definite on the null space of A_eq, is named when every other one holds.
std::string invalid_input_reason(const DynamicProblem& problem);

// The text of `problem` in the file format (17 significant digits: reads back exactly).
std::string format_problem(const DynamicProblem& problem);

// Writes atomically: a temporary file beside `path`, renamed over it when complete.
bool write_problem(const std::string& path, const DynamicProblem& problem, std::string& error);

// Conversions between fixed-size and dynamic-size instances.
template <int N, int NEq, int NIneq>
DynamicProblem to_dynamic(const qp::Problem<N, NEq, NIneq>& p) {
  DynamicProblem d;
  d.H = p.H;
  d.g = p.g;
  d.A_eq = p.A_eq;
  d.b_eq = p.b_eq;
  d.A = p.A;
  d.l = p.l;
  d.u = p.u;
  d.lx = p.lx;
  d.ux = p.ux;
  return d;
}

// Returns false if the sizes differ.
template <int N, int NEq, int NIneq>
bool to_fixed(const DynamicProblem& d, qp::Problem<N, NEq, NIneq>& p) {
  if ((N != Eigen::Dynamic && d.num_variables() != N) ||
      (NEq != Eigen::Dynamic && d.num_equalities() != NEq) ||
      (NIneq != Eigen::Dynamic && d.num_inequalities() != NIneq)) {
    return false;
  }
  p.resize(d.num_variables(), d.num_equalities(), d.num_inequalities());
  p.H = d.H;
  p.g = d.g;
  p.A_eq = d.A_eq;
  p.b_eq = d.b_eq;
  p.A = d.A;
  p.l = d.l;
  p.u = d.u;
  p.lx = d.lx;
  p.ux = d.ux;
  return true;
}

}  // namespace ergolift::qp_file
