# Simulated CiA 402 drives: CANopen slaves that answer NMT, SYNC and PDOs and walk the
# drive state machine, on any transport (they only see frames), for the scenario's drives.
add_library(ergolift_sim_drives STATIC src/simulated_drive.cpp src/simulated_drives.cpp)
target_include_directories(ergolift_sim_drives PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_sim_drives PUBLIC ergolift_core ergolift_platform_can)
