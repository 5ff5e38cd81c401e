# ergolift-rt: the robot computer's program, built for one generated scenario.
set(ERGOLIFT_RT_SCENARIO paper CACHE STRING "Generated scenario ergolift-rt is built for")

add_executable(ergolift-rt main.cpp bench.cpp)
target_link_libraries(ergolift-rt PRIVATE ergolift_config ergolift_controller_${ERGOLIFT_RT_SCENARIO}
                      ergolift_heap_counter)
target_compile_definitions(ergolift-rt PRIVATE
  ERGOLIFT_RT_CONTROLLER_HEADER="ergolift/gen/${ERGOLIFT_RT_SCENARIO}/controller.hpp"
  ERGOLIFT_RT_SCENARIO_TYPE=ergolift::gen::${ERGOLIFT_RT_SCENARIO}::Scenario
  ERGOLIFT_DEFAULT_SCENARIO="${CMAKE_SOURCE_DIR}/models/scenarios/${ERGOLIFT_RT_SCENARIO}.yaml")
