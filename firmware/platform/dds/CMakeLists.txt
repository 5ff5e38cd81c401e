# Robot side of the human-state stream: the DDS reader thread and the tick-side monitor.
find_package(Threads REQUIRED)

add_library(ergolift_platform_dds STATIC src/human_state_reader.cpp)
target_include_directories(ergolift_platform_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_platform_dds PUBLIC ergolift_msg_dds ergolift_shared Threads::Threads)
