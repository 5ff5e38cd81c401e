# The robot computer's loop: the drives' master on a transport and the cycle messages
# (ergolift_rt, shared with the simulator), and ergolift-rt, built for one generated scenario.
add_library(ergolift_rt STATIC src/drive_bus.cpp src/trace.cpp)
target_include_directories(ergolift_rt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_rt PUBLIC ergolift_core ergolift_platform_can)

set(ERGOLIFT_RT_SCENARIO paper CACHE STRING "Generated scenario ergolift-rt is built for")

# Built from generated code only: the scenario's kernels, contacts and parameters
# (ergolift_generate) and its drives' table (ergolift_generate_drives). At run time it reads
# a parameters file and the references file, never a scenario or a URDF.
ergolift_generate_drives(NAME ${ERGOLIFT_RT_SCENARIO}
  SCENARIO ${CMAKE_SOURCE_DIR}/models/scenarios/${ERGOLIFT_RT_SCENARIO}.yaml)
find_package(Threads REQUIRED)
add_executable(ergolift-rt main.cpp bench.cpp check.cpp parameters_command.cpp run.cpp run_realtime.cpp)
target_link_libraries(ergolift-rt PRIVATE ergolift_config ergolift_controller_${ERGOLIFT_RT_SCENARIO}
                      ergolift_drives_${ERGOLIFT_RT_SCENARIO} ergolift_heap_counter ergolift_rt
                      ergolift_platform_realtime ergolift_platform_dds Threads::Threads)
target_compile_definitions(ergolift-rt PRIVATE
  ERGOLIFT_RT_CONTROLLER_HEADER="ergolift/gen/${ERGOLIFT_RT_SCENARIO}/controller.hpp"
  ERGOLIFT_RT_DRIVES_HEADER="ergolift/gen/${ERGOLIFT_RT_SCENARIO}/drives.hpp"
  ERGOLIFT_RT_SCENARIO_TYPE=ergolift::gen::${ERGOLIFT_RT_SCENARIO}::Scenario
  ERGOLIFT_RT_DRIVES_TYPE=ergolift::gen::${ERGOLIFT_RT_SCENARIO}::Drives)

# The deploy bundle (deploy/): cmake --build build --target bundle writes
# build/bundle/ergolift-rt-<scenario>-<processor>.tar.gz: the program, its parameters and
# references, the self-test trace, the systemd unit and the bring-up README.
add_custom_target(bundle
  COMMAND ${CMAKE_COMMAND} -DRT=$<TARGET_FILE:ergolift-rt> -DSCENARIO=${ERGOLIFT_RT_SCENARIO}
          -DPROCESSOR=${CMAKE_SYSTEM_PROCESSOR} "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
          -DDEPLOY=${CMAKE_CURRENT_SOURCE_DIR}/deploy -DTRACE=${CMAKE_SOURCE_DIR}/tests/hil/traces/lift_start
          -DOUT=${CMAKE_BINARY_DIR}/bundle -P ${CMAKE_CURRENT_SOURCE_DIR}/deploy/make_bundle.cmake
  DEPENDS ergolift-rt
  VERBATIM)
