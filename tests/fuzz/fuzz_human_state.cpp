// The checks every person's sample passes before the hand-off (shared/msg/human_state.hpp)
// on any bytes: a sample is ok only when every value it holds is finite and in range.
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "ergolift/msg/human_state.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ergolift::msg::HumanState x;
  std::memcpy(&x, data, std::min(size, sizeof x));
  if (ergolift::msg::check(x) != ergolift::msg::HumanStateCheck::ok) return 0;
  if (x.n_joints > static_cast<std::uint32_t>(ergolift::msg::kMaxHumanJoints)) std::abort();
  for (std::uint32_t j = 0; j < x.n_joints; ++j)
    if (!std::isfinite(x.s[j]) || !std::isfinite(x.s_dot[j])) std::abort();
  for (const auto& w : x.shoe_wrench)
    for (double v : w)
      if (!std::isfinite(v)) std::abort();
  return 0;
}
