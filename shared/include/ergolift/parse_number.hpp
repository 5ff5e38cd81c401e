#pragma once
// A number read strictly from a command-line value or a cell of a text file: the whole text
// a finite decimal (std::stod alone accepts "1.5abc", "nan", "inf" and hexadecimal "0x10"). False otherwise;
// the caller names the file, the field and the value in its error.
#include <cmath>
#include <exception>
#include <string>

namespace ergolift {

inline bool parse_finite_number(const std::string& text, double& value) noexcept {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  if (text.empty() || used != text.size() || !std::isfinite(v) ||
      text.find_first_of("xX") != std::string::npos)
    return false;
  value = v;
  return true;
}

}  // namespace ergolift
