// ergolift-can-plan: reads the drives section of a scenario, prints each bus's load per
// control cycle, and fails (one line, exit 1) when the plan is invalid or over the limit.
#include <cstdio>
#include <string>

#include "ergolift/platform/bus_plan.hpp"
#include "ergolift/platform/drives_config.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: ergolift-can-plan <scenario.yaml>\n");
    return 2;
  }
  const auto loaded = ergolift::platform::load_drives_config(argv[1]);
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
  std::fputs(ergolift::platform::format_bus_plan(loaded.config, plan).c_str(), stdout);
  return 0;
}
