#pragma once
// Cyclone DDS configuration for ergolift's programs (setup only, never in the tick).
//
// Unless the user set CYCLONEDDS_URI, ergolift's DDS participants run loopback-only with the
// configuration shipped in host/stream/cyclonedds-loopback.xml (interface lo, no multicast,
// unicast discovery on 127.0.0.1). To reach other hosts, point CYCLONEDDS_URI at your own
// configuration before starting the program.
#include <cstdlib>
#include <string>

namespace ergolift::msg {

#ifdef ERGOLIFT_CYCLONEDDS_LOOPBACK_XML
inline constexpr const char* kLoopbackConfigPath = ERGOLIFT_CYCLONEDDS_LOOPBACK_XML;
#else
inline constexpr const char* kLoopbackConfigPath = "";
#endif

// Sets CYCLONEDDS_URI to `path` (default: the shipped loopback file) if it is not set.
// Returns the configuration in use. Call before creating the first participant.
inline std::string use_default_dds_config(const std::string& path = kLoopbackConfigPath) {
  if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri != nullptr && uri[0] != '\0') return uri;
  const std::string uri = "file://" + path;
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  return uri;
}

}  // namespace ergolift::msg
