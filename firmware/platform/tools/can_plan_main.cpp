// ergolift-can-plan: reads the drives section of a scenario, prints each bus's load per
// control cycle, and fails (one line, exit 1) when the plan is invalid or over the limit.
// With --emit-header FILE --name NAME it also writes the drives' table that the robot
// program compiles in (drives_table.hpp); at build time, through ergolift_generate_drives().
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "ergolift/platform/bus_plan.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "ergolift/platform/drives_table.hpp"
#include "ergolift/scenario/atomic_file.hpp"

namespace {

constexpr const char* kUsage =
    "usage: ergolift-can-plan SCENARIO [--emit-header FILE --name NAME] [--quiet]\n";

struct Options {
  std::string scenario, header, name;
  bool quiet = false;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if ((a == "--emit-header" || a == "--name") && v != nullptr) {
      (a == "--name" ? o.name : o.header) = v;
      ++i;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a.rfind("--", 0) != 0 && o.scenario.empty()) {
      o.scenario = a;
    } else {
      std::fprintf(stderr, "ergolift-can-plan: unknown or incomplete option '%s'\n%s", a.c_str(), kUsage);
      return false;
    }
  }
  if (o.scenario.empty() || o.header.empty() != o.name.empty()) {
    std::fputs(kUsage, stderr);
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  Options o;
  if (!parse(argc, argv, o)) return 2;
  const auto loaded = ergolift::platform::load_drives_config(o.scenario);
  if (!loaded.ok) {
    std::fprintf(stderr, "%s\n", loaded.error.c_str());
    return 1;
  }
  const auto plan = ergolift::platform::compute_bus_plan(loaded.config);
  std::string error;
  if (!ergolift::platform::check_bus_plan(loaded.config, plan, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  if (!o.header.empty()) {
    std::filesystem::create_directories(std::filesystem::path(o.header).parent_path());
    const std::string source = std::filesystem::path(o.scenario).filename().string();
    if (!ergolift::write_file_atomically(
            o.header, ergolift::platform::emit_drives_header(loaded.config, o.name, source), error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
  }
  if (!o.quiet) std::fputs(ergolift::platform::format_bus_plan(loaded.config, plan).c_str(), stdout);
  return 0;
}
