add_executable(ergolift_rbd_tests
  spatial_test.cpp
  free_body_test.cpp
  double_pendulum_test.cpp
  generic_checks_test.cpp)
target_link_libraries(ergolift_rbd_tests PRIVATE ergolift_rbd_checks ergolift_core ergolift_shared
  GTest::gtest_main)
gtest_discover_tests(ergolift_rbd_tests)

# Separate executable: it replaces the global operator new to count allocations.
add_executable(ergolift_rbd_allocation_tests allocation_test.cpp)
target_link_libraries(ergolift_rbd_allocation_tests PRIVATE ergolift_rbd_checks ergolift_core
  ergolift_test_heap_counter GTest::gtest_main)
gtest_discover_tests(ergolift_rbd_allocation_tests)

