# The robot computer's safety layer (firmware/core/include/ergolift/safety) on the paper's robot.
add_executable(safety_test torque_clamp_test.cpp supervisor_test.cpp input_checks_test.cpp)
target_link_libraries(safety_test PRIVATE ergolift_gen_paper ergolift_test_heap_counter ergolift_test_rtsan GTest::gtest_main)
gtest_discover_tests(safety_test DISCOVERY_TIMEOUT 60)
