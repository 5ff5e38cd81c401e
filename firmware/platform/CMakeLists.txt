# Linux side of the robot computer's CAN: transports (SocketCAN, in-memory bus, UDP tunnel,
# candump-log record and replay), the drives configuration and the bus plan check.
add_library(ergolift_platform_can STATIC
  src/atomic_file.cpp
  src/memory_bus.cpp
  src/udp_socket.cpp
  src/udp_tunnel.cpp
  src/socketcan.cpp
  src/candump_log.cpp
  src/drives_config.cpp
  src/bus_plan.cpp)
target_include_directories(ergolift_platform_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_platform_can PUBLIC ergolift_core PRIVATE yaml-cpp)

add_executable(ergolift-can-plan tools/can_plan_main.cpp)
target_link_libraries(ergolift-can-plan PRIVATE ergolift_platform_can)

# Other platform components live in their own subfolders (e.g. dds/).
ergolift_add_subdirectories()
