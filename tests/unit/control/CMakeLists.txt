# The controller on the paper scenario and on the reference models.
configure_file(reference.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/control_reference.yaml @ONLY)
ergolift_generate(NAME control_reference SCENARIO ${CMAKE_CURRENT_BINARY_DIR}/control_reference.yaml
                  CONTROLLER)

add_executable(controller_test controller_paper_test.cpp controller_reference_test.cpp
               advancement_test.cpp cone_test.cpp pseudo_inverse_test.cpp
               allocation_test.cpp qp_sizes_test.cpp)
target_link_libraries(controller_test PRIVATE ergolift_config ergolift_controller_paper
                      ergolift_controller_control_reference ergolift_heap_counter ergolift_test_rtsan GTest::gtest_main)
target_compile_definitions(controller_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
  ERGOLIFT_CONTROL_REFERENCE_SCENARIO="${CMAKE_CURRENT_BINARY_DIR}/control_reference.yaml")
gtest_discover_tests(controller_test DISCOVERY_TIMEOUT 60)
