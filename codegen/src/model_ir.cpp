#include "ergolift/codegen/model_ir.hpp"

namespace ergolift::codegen {

double ModelIR::total_mass() const {
  double m = 0.0;
  for (const auto& b : bodies) m += b.inertia.mass;
  return m;
}

int ModelIR::find_frame(const std::string& frame_name) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == frame_name) return static_cast<int>(i);
  return -1;
}

int ModelIR::find_joint(const std::string& joint_name) const {
  for (std::size_t i = 1; i < bodies.size(); ++i)
    if (bodies[i].joint_name == joint_name) return static_cast<int>(i);
  return -1;
}

}  // namespace ergolift::codegen
