// ergolift-rt: the real-time loop on the robot computer.
//   ergolift-rt bench [--scenario FILE] [--references FILE] [--ticks N] [--json]
#include <cstring>
#include <iostream>

#include "bench.hpp"

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "bench") == 0) return ergolift::rt::run_bench(argc - 1, argv + 1);
  std::cerr << "usage: ergolift-rt bench [--scenario FILE] [--references FILE] [--ticks N] [--json]\n";
  return 2;
}
