// ergolift <subcommand> [options]
//   stream   estimate the person's state from the suit and publish it over DDS
#include <cstring>
#include <iostream>

#include "ergolift/stream/run_stream.hpp"

namespace {

constexpr const char* kUsage =
    "usage: ergolift <subcommand> [options]\n"
    "  stream --input FILE|mvnx:FILE|synthetic [--rate HZ] ...   publish the human state\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "-h") == 0 || std::strcmp(argv[1], "--help") == 0) {
    std::cerr << kUsage;
    return argc < 2 ? 2 : 0;
  }
  const char* sub = argv[1];
  if (std::strcmp(sub, "stream") == 0) return ergolift::stream::run_stream(argc - 1, argv + 1);
  std::cerr << "ergolift: unknown subcommand '" << sub << "'\n" << kUsage;
  return 2;
}
