// A trace's cycles.csv (firmware/rt/trace.hpp) for a loop with three sensor values: any text
// is rows of finite numbers in order, or one clear error.
#include <cmath>
#include <cstdlib>

#include "ergolift/rt/trace.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> names = {"a[0]", "a[1]", "b"};
  std::vector<ergolift::rt::CycleRow> rows;
  std::string error;
  if (!ergolift::rt::read_cycles(ergolift::fuzz::as_file(data, size, ".csv"), names, rows, error)) {
    ergolift::fuzz::expect_one_line(error);
    if (!rows.empty()) std::abort();
    return 0;
  }
  for (const auto& r : rows)
    for (double v : r.values)
      if (!std::isfinite(v)) std::abort();
  return 0;
}
