#pragma once
// `ergolift plan`: plans the reference postures and writes the references file.
//   ergolift plan [--scenario FILE] [--heights FROM:TO:N] --out FILE [--json]
//                 [--robot-standoff M] [--human-standoff M]
// Returns the process exit code: 0 on success, 1 on an infeasible height, 2 on bad input.
namespace ergolift::planner {

int run_plan(int argc, char** argv);

}  // namespace ergolift::planner
