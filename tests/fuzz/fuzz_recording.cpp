// Suit and shoe recordings (host/perception/recording.hpp): any text is a recording or one
// InputError line; a recording read is written back and read again to the same sensors,
// shoes and frames.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "ergolift/input_error.hpp"
#include "ergolift/perception/recording.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ergolift::perception;
  const std::string path = ergolift::fuzz::as_file(data, size, ".rec");
  Recording recording;
  try {
    recording = read_recording(path);
  } catch (const ergolift::InputError& e) {
    ergolift::fuzz::expect_one_line(e.what());
    return 0;
  }
  const std::string again = path + ".again.rec";
  write_recording(again, recording);
  const Recording read_back = read_recording(again);  // an error here escapes: libFuzzer reports it
  std::remove(again.c_str());
  if (read_back.sensor_frames != recording.sensor_frames || read_back.shoes.size() != recording.shoes.size() ||
      read_back.frames.size() != recording.frames.size())
    std::abort();
  return 0;
}
