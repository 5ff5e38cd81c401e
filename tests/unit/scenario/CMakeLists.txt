# The scenario's readers (shared/scenario): the references file and the parameters file,
# good and bad files; the controller's parameters built from them for the paper scenario.
add_executable(test_scenario_files references_test.cpp parameters_test.cpp safety_parameters_test.cpp)
target_link_libraries(test_scenario_files PRIVATE ergolift_config ergolift_gen_paper GTest::gtest_main)
gtest_discover_tests(test_scenario_files DISCOVERY_TIMEOUT 60)
