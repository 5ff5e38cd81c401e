#pragma once
// What every fuzzer shares: the input as text, or as a file for the readers that take a path
// (in /dev/shm when there is one: the file system is not what is fuzzed).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace ergolift::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// The input written to a file of this process with the given extension; the same path on
// every call, so that nothing accumulates.
inline std::string as_file(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const std::string folder =
      std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path().string();
  const std::string path = folder + "/ergolift_fuzz_" + std::to_string(::getpid()) + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

// Every refusal is one line with something in it: anything else is a finding.
inline void expect_one_line(const std::string& message) {
  if (message.empty() || message.find('\n') != std::string::npos) std::abort();
}

}  // namespace ergolift::fuzz
