# The posture planner on the paper scenario and on the reference models.
configure_file(reference.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/plan_reference.yaml @ONLY)
ergolift_generate(NAME plan_reference SCENARIO ${CMAKE_CURRENT_BINARY_DIR}/plan_reference.yaml)

add_executable(planner_test planner_test.cpp)
target_link_libraries(planner_test PRIVATE ergolift_plan_command ergolift_planner ergolift_gen_paper
                      ergolift_gen_plan_reference yaml-cpp GTest::gtest_main)
target_compile_definitions(planner_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
  ERGOLIFT_PLAN_REFERENCE_SCENARIO="${CMAKE_CURRENT_BINARY_DIR}/plan_reference.yaml")
gtest_discover_tests(planner_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
