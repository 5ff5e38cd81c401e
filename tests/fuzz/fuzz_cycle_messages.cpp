// The lockstep loop's UDP messages (firmware/rt/cycle_messages.hpp): any datagram decodes
// or is refused, and one that decodes encodes back to the same bytes.
#include <cstdlib>
#include <cstring>
#include <vector>

#include "ergolift/rt/cycle_messages.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::uint32_t kMaxValues = 512;
  static double values[kMaxValues];
  ergolift::rt::MessageHeader h;
  if (!ergolift::rt::decode_message(data, size, h, values, kMaxValues)) return 0;
  std::vector<std::uint8_t> again(size);
  if (ergolift::rt::encode_message(h, values, again.data()) != size) std::abort();
  if (std::memcmp(again.data(), data, size) != 0) std::abort();
  return 0;
}
