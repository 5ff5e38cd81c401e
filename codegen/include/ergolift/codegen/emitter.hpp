#pragma once
// Model IR -> C++ headers. Emission is a pure function of its inputs: the same scenario
// and URDFs give byte-identical files, so that regeneration rebuilds nothing.
#include <map>
#include <string>
#include <vector>

#include "ergolift/codegen/model_ir.hpp"
#include "ergolift/scenario/scenario.hpp"

namespace ergolift::codegen {

// Relative path (from the output root) -> file content.
using GeneratedFiles = std::map<std::string, std::string>;

// Emits the headers of one scenario under ergolift/gen/<name>/.
GeneratedFiles emit_scenario(const scenario::Scenario& scenario, const std::vector<ModelIR>& models,
                             const std::string& name);

// Emits ergolift/gen/<name>/controller.{hpp,cpp}: the controller instantiated once for the
// scenario (its translation unit), and the header that every other unit includes.
GeneratedFiles emit_controller(const scenario::Scenario& scenario, const std::string& name);

// A C++ identifier for a URDF name (invalid characters become '_'; keywords get '_').
std::string identifier(const std::string& name);

}  // namespace ergolift::codegen
