# The robot's own estimates (firmware/core/include/ergolift/estimation), on the paper's robot
# and on iCub 3: against synthetic truth here, against the simulator's in tests/sim.
add_executable(estimation_test base_estimator_test.cpp object_estimator_test.cpp human_inputs_test.cpp
               own_estimates_test.cpp)
target_link_libraries(estimation_test PRIVATE ergolift_gen_paper ergolift_gen_control_reference
                      ergolift_test_heap_counter GTest::gtest_main)
gtest_discover_tests(estimation_test DISCOVERY_TIMEOUT 60)
