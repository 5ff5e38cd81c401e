// `ergolift-rt parameters`: the parameters the program was built with, as a parameters file
// (the scenario's `parameters:` keys at the top level, every value to the last digit), for
// an operator to edit and pass back with --parameters; read back unchanged, it changes
// nothing.
#include "parameters_command.hpp"

#include <cstdio>
#include <cstring>
#include <iostream>

#include ERGOLIFT_RT_CONTROLLER_HEADER  // first: the controller is compiled once, in its library
#include "ergolift/config/controller_config.hpp"

namespace ergolift::rt {

int run_parameters(int argc, char** argv) {
  if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::cout << "usage: ergolift-rt parameters\n"
                 "  prints the compiled-in parameters as a parameters file (ergolift-rt run --parameters FILE)\n";
    return 0;
  }
  if (argc > 1) {
    std::cerr << "ergolift-rt parameters: unknown option '" << argv[1] << "'\n";
    return 2;
  }
  using S = ERGOLIFT_RT_SCENARIO_TYPE;
  std::cout << "# The parameters ergolift-rt was built with (scenario " << S::name
            << "); edit and pass with --parameters FILE.\n";
  char number[32];
  for (const auto& [key, values] : config::generated_parameters<S>()) {
    std::cout << key << ": [";
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::snprintf(number, sizeof number, "%.17g", values[i]);
      std::cout << (i > 0 ? ", " : "") << number;
    }
    std::cout << "]\n";
  }
  return 0;
}

}  // namespace ergolift::rt
