// Xsens MVNX files (host/perception/mvnx.hpp): any text is a suit export or one InputError
// line; a file read is written back and read again to the same segments, sensors and frames,
// and turns into a recording (segment 0 as an IMU) or one InputError line.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ergolift/input_error.hpp"
#include "ergolift/perception/mvnx.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ergolift::perception;
  const std::string path = ergolift::fuzz::as_file(data, size, ".mvnx");
  Mvnx mvnx;
  try {
    mvnx = read_mvnx(path);
  } catch (const ergolift::InputError& e) {
    ergolift::fuzz::expect_one_line(e.what());
    return 0;
  }
  const std::string again = path + ".again.mvnx";
  write_mvnx(again, mvnx);
  const Mvnx read_back = read_mvnx(again);  // an error here escapes: libFuzzer reports it
  std::remove(again.c_str());
  if (read_back.segments != mvnx.segments || read_back.sensors != mvnx.sensors ||
      read_back.frames.size() != mvnx.frames.size())
    std::abort();
  if (mvnx.segments.empty()) return 0;
  try {
    (void)to_recording(mvnx, {{mvnx.segments[0], "pelvis_imu"}}, /*with_positions=*/true, path);
  } catch (const ergolift::InputError& e) {
    ergolift::fuzz::expect_one_line(e.what());
  }
  return 0;
}
