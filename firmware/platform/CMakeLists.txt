# Linux side of the robot computer's CAN: transports (SocketCAN, in-memory bus, UDP tunnel,
# candump-log record and replay), the drives configuration and the bus plan check.
add_library(ergolift_platform_can STATIC
  src/memory_bus.cpp
  src/udp_socket.cpp
  src/udp_tunnel.cpp
  src/socketcan.cpp
  src/socketcan_channels.cpp
  src/candump_log.cpp
  src/drives_config.cpp
  src/drives_table_emitter.cpp
  src/bus_plan.cpp)
target_include_directories(ergolift_platform_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_platform_can PUBLIC ergolift_core ergolift_scenario PRIVATE yaml-cpp)

add_executable(ergolift-can-plan tools/can_plan_main.cpp)
target_link_libraries(ergolift-can-plan PRIVATE ergolift_platform_can)

# Other platform components live in their own subfolders (e.g. dds/).
ergolift_add_subdirectories()

# ergolift_generate_drives(NAME <name> SCENARIO <file>): the scenario's drives' table,
# checked against the bus plan, as ergolift/gen/<name>/drives.hpp of the INTERFACE target
# ergolift_drives_<name> (drives_table.hpp): what the robot program compiles in instead of
# reading the scenario file. ERGOLIFT_CAN_PLAN: the build machine's ergolift-can-plan in a
# cross build, where the one built here is the target's.
function(ergolift_generate_drives)
  cmake_parse_arguments(GEN "" "NAME;SCENARIO" "" ${ARGN})
  set(can_plan ergolift-can-plan)
  if(DEFINED ERGOLIFT_CAN_PLAN)
    set(can_plan ${ERGOLIFT_CAN_PLAN})
  endif()
  set(root ${CMAKE_BINARY_DIR}/generated/${GEN_NAME}_drives)
  set(header ${root}/ergolift/gen/${GEN_NAME}/drives.hpp)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${can_plan} ${GEN_SCENARIO} --emit-header ${header} --name ${GEN_NAME} --quiet
    DEPENDS ${can_plan} ${GEN_SCENARIO}
    COMMENT "Generating the drives' table of scenario ${GEN_NAME}"
    VERBATIM)
  add_custom_target(ergolift_drives_${GEN_NAME}_files DEPENDS ${header})
  add_library(ergolift_drives_${GEN_NAME} INTERFACE)
  add_dependencies(ergolift_drives_${GEN_NAME} ergolift_drives_${GEN_NAME}_files)
  target_include_directories(ergolift_drives_${GEN_NAME} INTERFACE ${root})
  target_link_libraries(ergolift_drives_${GEN_NAME} INTERFACE ergolift_platform_can)
endfunction()
