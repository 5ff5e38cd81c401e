// QP instance files (host/qp/README.md): any text is a problem or one clear error; a problem
// the solver refuses has a reason.
#include <cstdlib>

#include "ergolift/qp_file/problem_file.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ergolift::qp_file::DynamicProblem problem;
  std::string error;
  if (!ergolift::qp_file::parse_problem(ergolift::fuzz::text(data, size), "fuzz.qp", problem, error)) {
    ergolift::fuzz::expect_one_line(error);
    return 0;
  }
  if (ergolift::qp_file::invalid_input_reason(problem).empty()) std::abort();
  ergolift::qp_file::DynamicProblem again;
  if (!ergolift::qp_file::parse_problem(ergolift::qp_file::format_problem(problem), "again.qp", again, error))
    std::abort();
  return 0;
}
