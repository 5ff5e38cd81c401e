# bench_can: encoding and decoding all drive frames of one tick (paper plan, 22 joints).
add_executable(bench_can bench_can.cpp)
target_link_libraries(bench_can PRIVATE ergolift_core ergolift_platform_can ergolift_sim_drives
                      benchmark::benchmark)
target_compile_definitions(bench_can PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
