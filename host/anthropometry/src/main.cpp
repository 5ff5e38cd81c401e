// ergolift-human --height H --mass M [--sex female|male] -o FILE
// Writes a 29-DoF human URDF scaled from de Leva (1996). On bad input prints one line naming
// the option and the value, exits 2, and writes nothing; the file is written to a temporary
// file in the same folder and renamed into place.

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "ergolift/anthropometry/human_model.hpp"
#include "ergolift/scenario/atomic_file.hpp"

namespace {

namespace an = ergolift::anthropometry;

constexpr const char* program = "ergolift-human";
constexpr int exit_usage = 2;
constexpr int exit_io = 1;

[[noreturn]] void fail(int code, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", program, message.c_str());
  std::exit(code);
}

void usage() {
  std::printf(
      "usage: %s --height H --mass M [--sex female|male] -o FILE\n"
      "  --height H   stature in metres, sole to vertex (%g to %g)\n"
      "  --mass M     body mass in kilograms (%g to %g)\n"
      "  --sex S      female or male (default male): which de Leva (1996) table\n"
      "  -o, --output FILE   the URDF to write\n",
      program, an::min_height_m, an::max_height_m, an::min_mass_kg, an::max_mass_kg);
}

double parse_number(const std::string& option, const std::string& text, double lo, double hi,
                    const char* unit) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v)) {
    fail(exit_usage, option + ": '" + text + "' is not a number");
  }
  if (v < lo || v > hi) {
    char range[64];
    std::snprintf(range, sizeof range, "%g to %g %s", lo, hi, unit);
    fail(exit_usage, option + ": '" + text + "' is outside the plausible range " + range);
  }
  return v;
}

void write_atomically(const std::string& path, const std::string& text) {
  std::string error;
  if (!ergolift::write_file_atomically(path, text, error)) fail(exit_io, "-o: " + error);
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<double> height, mass;
  std::optional<an::Sex> sex;
  std::optional<std::string> output;

  for (int i = 1; i < argc; ++i) {
    const std::string option = argv[i];
    if (option == "-h" || option == "--help") {
      usage();
      return 0;
    }
    const bool known = option == "--height" || option == "--mass" || option == "--sex" ||
                       option == "-o" || option == "--output";
    if (!known) fail(exit_usage, "unknown option '" + option + "'");
    if (i + 1 >= argc) fail(exit_usage, option + ": missing value");
    const std::string value = argv[++i];
    if (option == "--height") {
      if (height) fail(exit_usage, option + ": given twice ('" + value + "')");
      height = parse_number(option, value, an::min_height_m, an::max_height_m, "m");
    } else if (option == "--mass") {
      if (mass) fail(exit_usage, option + ": given twice ('" + value + "')");
      mass = parse_number(option, value, an::min_mass_kg, an::max_mass_kg, "kg");
    } else if (option == "--sex") {
      if (sex) fail(exit_usage, option + ": given twice ('" + value + "')");
      if (value == "female") {
        sex = an::Sex::female;
      } else if (value == "male") {
        sex = an::Sex::male;
      } else {
        fail(exit_usage, option + ": '" + value + "' is not female or male");
      }
    } else {
      if (output) fail(exit_usage, option + ": given twice ('" + value + "')");
      if (value.empty()) fail(exit_usage, option + ": '' is not a file name");
      output = value;
    }
  }
  if (!height) fail(exit_usage, "--height: missing (required, metres)");
  if (!mass) fail(exit_usage, "--mass: missing (required, kilograms)");
  if (!output) fail(exit_usage, "-o: missing (required, the URDF to write)");

  an::HumanParameters p;
  p.height_m = *height;
  p.mass_kg = *mass;
  p.sex = sex.value_or(an::Sex::male);
  write_atomically(*output, an::human_urdf(p));
  return 0;
}
