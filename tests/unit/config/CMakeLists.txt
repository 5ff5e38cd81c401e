# The reader of the planner's references file (firmware/config), good and bad files.
add_executable(test_config_references references_test.cpp)
target_link_libraries(test_config_references PRIVATE ergolift_config GTest::gtest_main)
gtest_discover_tests(test_config_references DISCOVERY_TIMEOUT 60)
