#pragma once
// Model IR -> C++ headers. Emission is a pure function of its inputs: the same scenario
// and URDFs give byte-identical files, so that regeneration rebuilds nothing.
#include <map>
#include <string>
#include <vector>

#include "ergolift/codegen/model_ir.hpp"
#include "ergolift/codegen/scenario.hpp"

namespace ergolift::codegen {

// Rows the controller's QP has per contact and per agent task (see firmware/core).
struct QpSizes {
  int variables = 0;     // one wrench (6) per contact
  int equalities = 0;    // the force tasks: 6 per agent (momentum or object pose)
  int inequalities = 0;  // the contact wrench cones
};
// 16 rows of the closed-form contact wrench cone of a rectangle (Caron, Pham, Nakamura,
// ICRA 2015), the minimum normal force, and the two rows of the torsional friction bound.
inline constexpr int kConeRowsPerContact = 19;
QpSizes qp_sizes(const Scenario& scenario);

// Relative path (from the output root) -> file content.
using GeneratedFiles = std::map<std::string, std::string>;

// Emits the headers of one scenario under ergolift/gen/<name>/.
GeneratedFiles emit_scenario(const Scenario& scenario, const std::vector<ModelIR>& models,
                             const std::string& name);

// Emits ergolift/gen/<name>/controller.{hpp,cpp}: the controller instantiated once for the
// scenario (its translation unit), and the header that every other unit includes.
GeneratedFiles emit_controller(const Scenario& scenario, const std::string& name);

// A C++ identifier for a URDF name (invalid characters become '_'; keywords get '_').
std::string identifier(const std::string& name);

}  // namespace ergolift::codegen
