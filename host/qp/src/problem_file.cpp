#include "ergolift/qp_file/problem_file.hpp"

#include "ergolift/scenario/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace ergolift::qp_file {
namespace {

constexpr const char* kMagic = "ergolift-qp-problem";
constexpr int kVersion = 1;

// Splits text into whitespace-separated tokens, skipping '#' comments, keeping line numbers.
class Tokens {
 public:
  Tokens(const std::string& text, const std::string& name) : text_(text), name_(name) {}

  // Next token, or false at the end of the text.
  bool next(std::string& token, int& line) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
               text_[pos_] != '#') {
          ++pos_;
        }
        token = text_.substr(start, pos_ - start);
        line = line_;
        return true;
      }
    }
    line = line_;
    return false;
  }

  std::string where(int line) const { return name_ + ":" + std::to_string(line) + ": "; }

 private:
  const std::string& text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

class Parser {
 public:
  Parser(const std::string& text, const std::string& name) : tokens_(text, name) {}

  bool keyword(const char* expected) {
    std::string token;
    int line = 0;
    if (!next(token, line)) return fail(line, std::string("expected '") + expected + "'", "end of file");
    if (token != expected) return fail(line, std::string("expected '") + expected + "'", token);
    return true;
  }

  bool integer(const char* what, int& value) {
    std::string token;
    int line = 0;
    if (!next(token, line)) return fail(line, std::string("expected ") + what, "end of file");
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(token.c_str(), &end, 10);
    if (errno != 0 || end == token.c_str() || *end != '\0' || v < 0 || v > 1000000) {
      return fail(line, std::string("expected ") + what + " (a non-negative integer)", token);
    }
    value = static_cast<int>(v);
    return true;
  }

  bool number(const std::string& what, double& value) {
    std::string token;
    int line = 0;
    if (!next(token, line)) return fail(line, "expected a number for " + what, "end of file");
    char* end = nullptr;
    errno = 0;
    value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || (errno == ERANGE && std::isinf(value))) {
      return fail(line, "expected a number for " + what, token);
    }
    return true;
  }

  template <typename M>
  bool matrix(const char* name, M& m) {
    if (!keyword(name)) return false;
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      for (Eigen::Index j = 0; j < m.cols(); ++j) {
        std::string what = std::string(name) + "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
        if (m.cols() == 1) what = std::string(name) + "(" + std::to_string(i) + ")";
        if (!number(what, m(i, j))) return false;
      }
    }
    return true;
  }

  bool end() {
    std::string token;
    int line = 0;
    if (next(token, line)) return fail(line, "expected the end of the file", token);
    return true;
  }

  bool fail(int line, const std::string& expected, const std::string& got) {
    error = tokens_.where(line) + expected + ", got '" + got + "'";
    return false;
  }
  // About the last token read.
  bool fail_last(const std::string& expected, const std::string& got) {
    return fail(last_line_, expected, got);
  }

  std::string error;

 private:
  bool next(std::string& token, int& line) {
    const bool found = tokens_.next(token, line);
    last_line_ = line;
    return found;
  }

  Tokens tokens_;
  int last_line_ = 1;
};

void append_row(std::ostringstream& out, const double* values, Eigen::Index count,
                Eigen::Index stride) {
  char buffer[40];
  for (Eigen::Index j = 0; j < count; ++j) {
    const double v = values[j * stride];
    if (std::isinf(v)) {
      out << (v > 0 ? "inf" : "-inf");
    } else if (std::isnan(v)) {
      out << "nan";
    } else {
      std::snprintf(buffer, sizeof buffer, "%.17g", v);
      out << buffer;
    }
    out << (j + 1 < count ? " " : "");
  }
  out << '\n';
}

template <typename M>
void append_matrix(std::ostringstream& out, const char* name, const M& m) {
  out << name << '\n';
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = m;
  for (Eigen::Index i = 0; i < rows.rows(); ++i) append_row(out, rows.row(i).data(), rows.cols(), 1);
}

template <typename V>
void append_vector(std::ostringstream& out, const char* name, const V& v) {
  out << name << '\n';
  if (v.size() > 0) append_row(out, v.data(), v.size(), 1);
}

}  // namespace

bool parse_problem(const std::string& text, const std::string& name, DynamicProblem& problem,
                   std::string& error) {
  Parser parser(text, name);
  int version = 0;
  int n = 0;
  int n_eq = 0;
  int n_ineq = 0;
  bool ok = parser.keyword(kMagic) && parser.integer("the format version", version);
  if (ok && version != kVersion) {
    ok = parser.fail_last("expected format version 1", std::to_string(version));
  }
  ok = ok && parser.keyword("sizes") && parser.integer("n (variables)", n) &&
       parser.integer("n_eq (equalities)", n_eq) && parser.integer("n_ineq (inequality rows)", n_ineq);
  if (ok && n == 0) ok = parser.fail_last("expected at least one variable", "0");
  // The sizes must fit the text before anything is allocated for them: every number takes at
  // least two characters (a digit and a separator). "sizes 1000000 1 1" would ask for 8 TB.
  if (ok) {
    const long long N = n, E = n_eq, I = n_ineq;
    const long long numbers = N * N + N + E * N + E + I * N + 2 * I + 2 * N;
    const long long room = static_cast<long long>(text.size() / 2) + 1;
    if (numbers > room)
      ok = parser.fail_last("expected sizes whose " + std::to_string(numbers) +
                                " numbers fit in the file (room for at most " + std::to_string(room) + ")",
                            std::to_string(n) + " " + std::to_string(n_eq) + " " + std::to_string(n_ineq));
  }
  if (ok) problem.resize(n, n_eq, n_ineq);
  ok = ok && parser.matrix("H", problem.H) && parser.matrix("g", problem.g) &&
       parser.matrix("A_eq", problem.A_eq) && parser.matrix("b_eq", problem.b_eq) &&
       parser.matrix("A", problem.A) && parser.matrix("l", problem.l) &&
       parser.matrix("u", problem.u) && parser.matrix("lx", problem.lx) &&
       parser.matrix("ux", problem.ux) && parser.end();
  if (!ok) error = parser.error;
  return ok;
}

bool read_problem(const std::string& path, DynamicProblem& problem, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open the file";
    return false;
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  return parse_problem(contents.str(), path, problem, error);
}

namespace {

std::string entry(const char* name, Eigen::Index i, Eigen::Index j = -1) {
  return std::string(name) + "(" + std::to_string(i) + (j >= 0 ? ", " + std::to_string(j) : "") + ")";
}

std::string value(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

template <typename M>
std::string first_non_finite(const char* name, const M& m) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (!std::isfinite(m(i, j))) return (m.cols() == 1 ? entry(name, i) : entry(name, i, j)) + " is " + value(m(i, j));
  return "";
}

template <typename V>
std::string bounds_problem(const char* lo_name, const V& lo, const char* hi_name, const V& hi) {
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    if (std::isnan(lo(i))) return entry(lo_name, i) + " is nan";
    if (std::isnan(hi(i))) return entry(hi_name, i) + " is nan";
    if (lo(i) == INFINITY) return entry(lo_name, i) + " is +inf (a lower bound no x meets)";
    if (hi(i) == -INFINITY) return entry(hi_name, i) + " is -inf (an upper bound no x meets)";
    if (lo(i) > hi(i))
      return entry(lo_name, i) + " = " + value(lo(i)) + " is above " + entry(hi_name, i) + " = " + value(hi(i));
  }
  return "";
}

}  // namespace

std::string invalid_input_reason(const DynamicProblem& p) {
  for (const std::string& why : {first_non_finite("H", p.H), first_non_finite("g", p.g),
                                 first_non_finite("A_eq", p.A_eq), first_non_finite("b_eq", p.b_eq),
                                 first_non_finite("A", p.A), bounds_problem("l", p.l, "u", p.u),
                                 bounds_problem("lx", p.lx, "ux", p.ux)})
    if (!why.empty()) return why;
  // The solver's tolerance: 1e-12 of the largest diagonal entry (at least 1e-12).
  const double largest = p.H.rows() > 0 ? p.H.diagonal().cwiseAbs().maxCoeff() : 0.0;
  const double tolerance = 1e-12 * std::max(1.0, largest);
  for (Eigen::Index j = 0; j < p.H.cols(); ++j)
    for (Eigen::Index i = j + 1; i < p.H.rows(); ++i)
      if (!(std::abs(p.H(i, j) - p.H(j, i)) <= tolerance))
        return "H is not symmetric: " + entry("H", i, j) + " = " + value(p.H(i, j)) + " but " + entry("H", j, i) +
               " = " + value(p.H(j, i));
  return "H is not positive definite on the null space of A_eq";
}

std::string format_problem(const DynamicProblem& p) {
  std::ostringstream out;
  out << "# One QP instance: minimise 1/2 x'Hx + g'x  s.t.  A_eq x = b_eq, l <= A x <= u, "
         "lx <= x <= ux\n";
  out << kMagic << ' ' << kVersion << '\n';
  out << "sizes " << p.num_variables() << ' ' << p.num_equalities() << ' '
      << p.num_inequalities() << '\n';
  append_matrix(out, "H", p.H);
  append_vector(out, "g", p.g);
  append_matrix(out, "A_eq", p.A_eq);
  append_vector(out, "b_eq", p.b_eq);
  append_matrix(out, "A", p.A);
  append_vector(out, "l", p.l);
  append_vector(out, "u", p.u);
  append_vector(out, "lx", p.lx);
  append_vector(out, "ux", p.ux);
  return out.str();
}

bool write_problem(const std::string& path, const DynamicProblem& problem, std::string& error) {
  return write_file_atomically(path, format_problem(problem), error);
}

}  // namespace ergolift::qp_file
