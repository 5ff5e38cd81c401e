// Tests of the QP instance text format (host/qp/README.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include "ergolift/qp/dense_qp_solver.hpp"
#include "ergolift/qp_file/problem_file.hpp"
#include "ergolift/test/random_qp.hpp"
#include "paper_qp_sizes.hpp"

namespace {

using ergolift::qp_file::DynamicProblem;
using ergolift::qp::test_support::kN;
using ergolift::qp::test_support::kNEq;
using ergolift::qp::test_support::kNIneq;

bool same(const DynamicProblem& a, const DynamicProblem& b) {
  const auto eq = [](const auto& x, const auto& y) {
    if (x.rows() != y.rows() || x.cols() != y.cols()) return false;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const double u = x.data()[i];
      const double v = y.data()[i];
      if (!(u == v || (std::isnan(u) && std::isnan(v)))) return false;
    }
    return true;
  };
  return eq(a.H, b.H) && eq(a.g, b.g) && eq(a.A_eq, b.A_eq) && eq(a.b_eq, b.b_eq) &&
         eq(a.A, b.A) && eq(a.l, b.l) && eq(a.u, b.u) && eq(a.lx, b.lx) && eq(a.ux, b.ux);
}

TEST(QpFile, RoundTripIsExact) {
  auto problem = std::make_unique<ergolift::qp::Problem<kN, kNEq, kNIneq>>();
  ergolift::test::RandomQpSequence<kN, kNEq, kNIneq> sequence(1);
  sequence.get(*problem);
  const DynamicProblem original = ergolift::qp_file::to_dynamic(*problem);
  const std::string path = ::testing::TempDir() + "qp_round_trip.qp";
  std::string error;
  ASSERT_TRUE(ergolift::qp_file::write_problem(path, original, error)) << error;
  DynamicProblem loaded;
  ASSERT_TRUE(ergolift::qp_file::read_problem(path, loaded, error)) << error;
  EXPECT_TRUE(same(original, loaded));
  // And it solves to the same answer as the fixed-size instance.
  auto fixed = std::make_unique<ergolift::qp::Problem<kN, kNEq, kNIneq>>();
  ASSERT_TRUE(ergolift::qp_file::to_fixed(loaded, *fixed));
  auto solver = std::make_unique<ergolift::qp::DenseQpSolver<kN, kNEq, kNIneq>>();
  auto result = std::make_unique<ergolift::qp::Result<kN, kNEq, kNIneq>>();
  EXPECT_EQ(solver->solve(*fixed, *result), ergolift::qp::QpStatus::optimal);
  std::remove(path.c_str());
}

TEST(QpFile, SmallSizesAndEmptySections) {
  DynamicProblem p;
  p.resize(2, 0, 0);
  p.H << 2.0, 0.5, 0.5, 1.0;
  p.g << -1.0, std::numeric_limits<double>::denorm_min();
  p.lx << -std::numeric_limits<double>::infinity(), 0.0;
  p.ux << 1e300, std::numeric_limits<double>::infinity();
  const std::string text = ergolift::qp_file::format_problem(p);
  DynamicProblem q;
  std::string error;
  ASSERT_TRUE(ergolift::qp_file::parse_problem(text, "mem", q, error)) << error;
  EXPECT_TRUE(same(p, q));
}

std::string parse_error(const std::string& text) {
  DynamicProblem p;
  std::string error;
  EXPECT_FALSE(ergolift::qp_file::parse_problem(text, "bad.qp", p, error));
  return error;
}

const char* kValid =
    "ergolift-qp-problem 1\n"
    "sizes 2 1 1\n"
    "H\n1 0\n0 1\n"
    "g\n-1 -1\n"
    "A_eq\n1 1\n"
    "b_eq\n1\n"
    "A\n1 -1\n"
    "l\n-inf\n"
    "u\n0.5\n"
    "lx\n0 0\n"
    "ux\ninf inf\n";

TEST(QpFile, ValidTextParses) {
  DynamicProblem p;
  std::string error;
  ASSERT_TRUE(ergolift::qp_file::parse_problem(kValid, "ok.qp", p, error)) << error;
  EXPECT_EQ(p.num_variables(), 2);
  EXPECT_EQ(p.u(0), 0.5);
}

TEST(QpFile, ErrorsNameFileLineAndValue) {
  std::string text = kValid;
  text.replace(text.find("0.5"), 3, "0.5x");
  EXPECT_EQ(parse_error(text), "bad.qp:17: expected a number for u(0), got '0.5x'");

  text = kValid;
  text.replace(text.find("A_eq"), 4, "Aeq");
  EXPECT_EQ(parse_error(text), "bad.qp:8: expected 'A_eq', got 'Aeq'");

  EXPECT_EQ(parse_error(std::string(kValid) + "7\n"),
            "bad.qp:22: expected the end of the file, got '7'");
  EXPECT_EQ(parse_error("ergolift-qp-problem 1\nsizes 2 x 1\n"),
            "bad.qp:2: expected n_eq (equalities) (a non-negative integer), got 'x'");
  EXPECT_EQ(parse_error("ergolift-qp-problem 2\n"), "bad.qp:1: expected format version 1, got '2'");
  EXPECT_EQ(parse_error("something else"), "bad.qp:1: expected 'ergolift-qp-problem', got 'something'");
  const std::string truncated = std::string(kValid).substr(0, std::string(kValid).find("lx"));
  EXPECT_EQ(parse_error(truncated), "bad.qp:18: expected 'lx', got 'end of file'");
}

// Sizes are checked against the text before anything is allocated for them.
TEST(QpFile, SizesTheFileCannotHoldAreRefusedBeforeAllocating) {
  const std::string error = parse_error("ergolift-qp-problem 1\nsizes 1000000 1 1\nH\n1\n");
  EXPECT_EQ(error.rfind("bad.qp:2: expected sizes whose 1000005000003 numbers fit in the file", 0), 0u) << error;
  EXPECT_NE(error.find("got '1000000 1 1'"), std::string::npos) << error;
}

// What the solver refuses as invalid_input, in words naming the entry.
TEST(QpFile, InvalidInputIsExplainedEntryByEntry) {
  DynamicProblem base;
  std::string error;
  ASSERT_TRUE(ergolift::qp_file::parse_problem(kValid, "ok.qp", base, error)) << error;
  ergolift::qp::DenseQpSolver<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic> solver(2, 1, 1);
  ergolift::qp::Result<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic> result;
  result.resize(2, 1, 1);
  struct Case {
    void (*edit)(DynamicProblem&);
    const char* reason;
  };
  const Case cases[] = {
      {[](DynamicProblem& p) { p.H(0, 1) = std::numeric_limits<double>::quiet_NaN(); }, "H(0, 1) is nan"},
      {[](DynamicProblem& p) { p.g(1) = std::numeric_limits<double>::infinity(); }, "g(1) is inf"},
      {[](DynamicProblem& p) { p.H(0, 1) = 0.5; }, "H is not symmetric: H(1, 0) = 0 but H(0, 1) = 0.5"},
      {[](DynamicProblem& p) { p.l(0) = 2.0; }, "l(0) = 2 is above u(0) = 0.5"},
      {[](DynamicProblem& p) { p.lx(1) = std::numeric_limits<double>::infinity(); }, "lx(1) is +inf"},
      {[](DynamicProblem& p) { p.H(1, 1) = -1.0; }, "H is not positive definite on the null space of A_eq"},
  };
  for (const Case& c : cases) {
    DynamicProblem p = base;
    c.edit(p);
    EXPECT_EQ(solver.solve(p, result), ergolift::qp::QpStatus::invalid_input) << c.reason;
    EXPECT_EQ(ergolift::qp_file::invalid_input_reason(p).rfind(c.reason, 0), 0u)
        << ergolift::qp_file::invalid_input_reason(p);
  }
}

TEST(QpFile, MissingFile) {
  DynamicProblem p;
  std::string error;
  EXPECT_FALSE(ergolift::qp_file::read_problem("/nonexistent/x.qp", p, error));
  EXPECT_EQ(error, "/nonexistent/x.qp: cannot open the file");
}

}  // namespace
