#pragma once
// Indices of a generated model's joints and frames by name (setup code: the names are the
// URDF's and the scenario's; the generated enums name them at compile time).
#include <string_view>

namespace ergolift::rbd {

// Index of a model frame by name, or -1.
template <class Model>
constexpr int frame_index(std::string_view name) noexcept {
  for (int f = 0; f < Model::n_frames; ++f)
    if (Model::frame_names[f] == name) return f;
  return -1;
}

// Index of a driven joint by name, or -1.
template <class Model>
constexpr int joint_index(std::string_view name) noexcept {
  for (int j = 0; j < Model::n_joints; ++j)
    if (Model::joint_names[j] == name) return j;
  return -1;
}

}  // namespace ergolift::rbd
