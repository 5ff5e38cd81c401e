// ergolift-plan: `ergolift plan` as its own program (see run_plan.hpp).
#include "ergolift/planner/run_plan.hpp"

int main(int argc, char** argv) { return ergolift::planner::run_plan(argc, argv); }
