// candump -l logs (firmware/platform/candump_log.hpp): any text is a log or one clear error,
// and a log read back from its own formatting is the same log.
#include <cstdlib>

#include "ergolift/platform/candump_log.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ergolift::platform::CandumpLog log;
  std::string error;
  if (!ergolift::platform::parse_candump(ergolift::fuzz::text(data, size), "fuzz.log", log, error)) {
    ergolift::fuzz::expect_one_line(error);
    return 0;
  }
  const std::string once = ergolift::platform::format_candump(log);
  ergolift::platform::CandumpLog again;
  if (!ergolift::platform::parse_candump(once, "again.log", again, error)) std::abort();
  if (ergolift::platform::format_candump(again) != once) std::abort();
  return 0;
}
