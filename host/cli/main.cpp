// ergolift <subcommand> [options]
//   sim      the collaborative lift against a simulated robot, box and person (MuJoCo)
//   plan     the postural-ergonomics planner: reference postures for a sweep of box heights
//   stream   estimate the person's state from the suit and publish it over DDS
#include <cstring>
#include <iostream>

#include "ergolift/planner/run_plan.hpp"
#include "ergolift/sim/simulation.hpp"
#include "ergolift/stream/run_stream.hpp"

namespace {

constexpr const char* kUsage =
    "usage: ergolift <subcommand> [options]\n"
    "  sim [--scenario F] [--motion lift|updown|FILE] [--out DIR] [--json]   simulated lift\n"
    "  plan [--scenario F] --heights 0.35:0.75:N --out FILE [--json]   plan reference postures\n"
    "  stream --input FILE|mvnx:FILE|synthetic [--rate HZ] ...   publish the human state\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  if (std::strcmp(argv[1], "-h") == 0 || std::strcmp(argv[1], "--help") == 0) {
    std::cout << kUsage;
    return 0;
  }
  const char* sub = argv[1];
  if (std::strcmp(sub, "sim") == 0) return ergolift::sim::run_sim(argc - 1, argv + 1);
  if (std::strcmp(sub, "plan") == 0) return ergolift::planner::run_plan(argc - 1, argv + 1);
  if (std::strcmp(sub, "stream") == 0) return ergolift::stream::run_stream(argc - 1, argv + 1);
  std::cerr << "ergolift: unknown subcommand '" << sub << "'\n" << kUsage;
  return 2;
}
