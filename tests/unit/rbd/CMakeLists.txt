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


# Each rbd header alone with the generated models: compiles, links and runs.
add_executable(ergolift_rbd_standalone_headers_test
  standalone/standalone_headers_test.cpp
  standalone/forward_kinematics.cpp
  standalone/crba.cpp
  standalone/rnea.cpp
  standalone/jacobian.cpp
  standalone/jdot_nu.cpp
  standalone/centroidal.cpp
  standalone/center_of_mass.cpp
  standalone/tree_cholesky.cpp)
target_link_libraries(ergolift_rbd_standalone_headers_test PRIVATE ergolift_gen_paper ergolift_gen_arm GTest::gtest_main)
gtest_discover_tests(ergolift_rbd_standalone_headers_test)
