#pragma once
// A human-readable summary of a scenario's coupled model.
#include <ostream>
#include <vector>

#include "ergolift/codegen/model_ir.hpp"
#include "ergolift/scenario/scenario.hpp"

namespace ergolift::codegen {

void print_summary(std::ostream& out, const scenario::Scenario& scenario,
                   const std::vector<ModelIR>& models);

}  // namespace ergolift::codegen
