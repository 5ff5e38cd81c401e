# The host posture planner (coupled static optimisation with NLopt) and `ergolift plan`.
find_package(NLopt REQUIRED)

# The templated planner: header-only, for any generated scenario.
add_library(ergolift_planner INTERFACE)
target_include_directories(ergolift_planner INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_planner INTERFACE ergolift_core ergolift_scenario NLopt::nlopt
                      Eigen3::Eigen)

# run_plan() on the paper scenario's kernels (the shared CLI links this library).
add_library(ergolift_plan_command STATIC src/run_plan.cpp)
target_link_libraries(ergolift_plan_command PUBLIC ergolift_planner ergolift_gen_paper)
target_compile_definitions(ergolift_plan_command PRIVATE
  ERGOLIFT_DEFAULT_SCENARIO="${CMAKE_SOURCE_DIR}/models/scenarios/paper.yaml")

add_executable(ergolift-plan src/ergolift_plan_main.cpp)
target_link_libraries(ergolift-plan PRIVATE ergolift_plan_command)
