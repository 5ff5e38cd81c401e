// The YAML readers (shared/scenario): a scenario, a parameters file, a references file and
// the drives' plan. Any text is read or refused with one InputError; the first byte picks
// the reader so that one corpus serves all four.
#include <cstdlib>

#include "ergolift/input_error.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "ergolift/scenario/parameters.hpp"
#include "ergolift/scenario/references.hpp"
#include "ergolift/scenario/scenario.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int reader = data[0] % 4;
  const std::string path = ergolift::fuzz::as_file(data + 1, size - 1, ".yaml");
  try {
    switch (reader) {
      case 0:
        (void)ergolift::scenario::load_scenario(path);
        break;
      case 1: {
        ergolift::scenario::ParameterSet base;
        base["period"] = {0.001};
        base["postural_kp"] = {1.0, 2.0};
        (void)ergolift::scenario::read_parameters_file(path, base);
        break;
      }
      case 2: {
        ergolift::scenario::ReferencesRequest request;
        request.robot_joints = {"hip", "knee"};
        request.human_joints = {"l_knee"};
        request.poses = data[0] & 4;
        request.even_heights = data[0] & 8;
        (void)ergolift::scenario::read_references(path, request);
        break;
      }
      default: {
        const auto result = ergolift::platform::load_drives_config(path);
        if (!result.ok) ergolift::fuzz::expect_one_line(result.error);
        break;
      }
    }
  } catch (const ergolift::InputError& e) {
    ergolift::fuzz::expect_one_line(e.what());
  }
  return 0;
}
