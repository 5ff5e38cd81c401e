#pragma once
// URDF (urdfdom) -> model IR: merges fixed joints, freezes held joints at their values,
// expresses every inertia in its body frame, checks physical consistency.
#include <string>
#include <vector>

#include "ergolift/codegen/model_ir.hpp"
#include "ergolift/scenario/scenario.hpp"

namespace ergolift::codegen {

// Builds one agent's IR; throws InputError naming the file and the element.
ModelIR build_model_ir(const scenario::AgentSpec& agent, const Eigen::Vector3d& gravity);

// Builds every agent of a scenario, in the scenario's order.
std::vector<ModelIR> build_scenario_ir(const scenario::Scenario& scenario);

}  // namespace ergolift::codegen
