# Closed-loop acceptance: the paper scenario's controller with the simulated world.
add_executable(sim_acceptance_test sim_acceptance_test.cpp)
target_link_libraries(sim_acceptance_test PRIVATE ergolift_sim_loop GTest::gtest_main)
target_compile_definitions(sim_acceptance_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
gtest_discover_tests(sim_acceptance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
