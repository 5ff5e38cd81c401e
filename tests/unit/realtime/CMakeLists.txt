# The robot computer's own clock and real-time setup (firmware/platform/realtime), the
# telemetry queue, and the cycle's parts besides the tick counted for allocations.
find_package(Threads REQUIRED)
add_executable(test_realtime periodic_clock_test.cpp realtime_setup_test.cpp spsc_queue_test.cpp
                             cycle_allocation_test.cpp realtime_scope_test.cpp)
target_link_libraries(test_realtime PRIVATE ergolift_platform_realtime ergolift_platform_dds ergolift_gen_paper ergolift_shared ergolift_core ergolift_test_heap_counter ergolift_test_rtsan Threads::Threads GTest::gtest_main)
gtest_discover_tests(test_realtime DISCOVERY_TIMEOUT 60)
