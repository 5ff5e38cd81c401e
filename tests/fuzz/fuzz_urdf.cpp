// The generator's front end on a URDF (codegen: the text check of every number, then
// urdfdom and the tree): any text is a model or one InputError.
#include <cstdlib>
#include <fstream>

#include "ergolift/codegen/ir_builder.hpp"
#include "ergolift/input_error.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ergolift::scenario::AgentSpec agent;
  agent.name = "robot";
  agent.urdf = ergolift::fuzz::as_file(data, size, ".urdf");
  agent.base = "base";
  agent.floating_base = true;
  try {
    (void)ergolift::codegen::build_model_ir(agent, Eigen::Vector3d(0.0, 0.0, -9.81));
  } catch (const ergolift::InputError& e) {
    ergolift::fuzz::expect_one_line(e.what());
  }
  return 0;
}
