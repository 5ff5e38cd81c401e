// ergolift-rt: the real-time loop on the robot computer.
//   ergolift-rt bench [--parameters FILE] [--references FILE] [--ticks N] [--json]
//   ergolift-rt check [--seconds S] [--ticks N] [--priority P] [--cpu C]   (check.cpp)
//   ergolift-rt parameters                                                 (parameters_command.cpp)
//   ergolift-rt [run] --can udp:LOCAL:PEER|replay:DIR ...   (run.cpp)
#include <cstring>
#include <iostream>

#include "bench.hpp"
#include "check.hpp"
#include "parameters_command.hpp"
#include "run.hpp"

namespace {

constexpr const char* kUsage =
    "usage: ergolift-rt bench [--parameters FILE] [--references FILE] [--ticks N] [--json]\n"
    "       ergolift-rt run --can udp:LOCAL:PEER --sensors udp:LOCAL:PEER --references FILE [--parameters FILE] [...]\n"
    "       ergolift-rt run --can replay:DIR [...]\n"
    "       ergolift-rt check [--seconds S] [--ticks N] [--priority P] [--cpu C]\n"
    "       ergolift-rt parameters\n"
    "The drives, the contacts and the default parameters are those of the scenario it was built for;\n"
    "--parameters FILE sets gains, weights and limits (the scenario's parameters: keys) over them.\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::cout << kUsage;
    return 0;
  }
  if (argc >= 2 && std::strcmp(argv[1], "bench") == 0) return ergolift::rt::run_bench(argc - 1, argv + 1);
  if (argc >= 2 && std::strcmp(argv[1], "check") == 0) return ergolift::rt::run_check(argc - 1, argv + 1);
  if (argc >= 2 && std::strcmp(argv[1], "parameters") == 0) return ergolift::rt::run_parameters(argc - 1, argv + 1);
  if (argc >= 2 && std::strcmp(argv[1], "run") == 0) return ergolift::rt::run_loop(argc - 1, argv + 1);
  // `run` is the default command: ergolift-rt --can replay:DIR ...
  if (argc >= 2 && std::strncmp(argv[1], "--", 2) == 0) return ergolift::rt::run_loop(argc, argv);
  std::cerr << kUsage;
  return 2;
}
