#pragma once
// Text from a file as it may stand in a one-line message: a control character (a newline in
// a value, a NUL) as \xNN, and at most `max` characters, then "...".
#include <cstdio>
#include <string>
#include <string_view>

namespace ergolift {

inline std::string printable(std::string_view text, std::size_t max = 80) {
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7F) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > max) out += "...";
  return out;
}

}  // namespace ergolift
