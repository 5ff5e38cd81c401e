# Solver tests: one executable, several translation units (they build in parallel). The
# "paper size" tests take the size of the controller's QP from the generated paper scenario
# (paper_qp_sizes.hpp), hence ergolift_gen_paper.
# Not in the cross builds' set: its four files of instantiations at the controller's size
# are the longest compile there, and the HIL replays solve the controller's own QPs on the
# target; the file tests and ergolift-qp's known answers below run there.
if(NOT ERGOLIFT_TEST_SET STREQUAL "firmware")
  add_executable(test_qp_solver test_qp_random.cpp test_qp_cases.cpp test_qp_warm_start.cpp
                                test_qp_proximal.cpp)
  target_link_libraries(test_qp_solver PRIVATE ergolift_core ergolift_gen_paper
                        ergolift_test_random_qp ergolift_test_heap_counter GTest::gtest_main)
  target_compile_definitions(test_qp_solver PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
  gtest_discover_tests(test_qp_solver DISCOVERY_TIMEOUT 60)
endif()

add_executable(test_qp_file test_qp_file.cpp)
target_link_libraries(test_qp_file PRIVATE ergolift_qp_file ergolift_gen_paper
                      ergolift_test_random_qp GTest::gtest_main)
gtest_discover_tests(test_qp_file DISCOVERY_TIMEOUT 60)

# The ergolift-qp program on a dumped file: exit 0 (optimal) and the expected solution.
add_test(NAME ergolift_qp.solves_dumped_file
         COMMAND ergolift-qp ${CMAKE_CURRENT_SOURCE_DIR}/data/two_variables.qp)
set_tests_properties(ergolift_qp.solves_dumped_file PROPERTIES
                     PASS_REGULAR_EXPRESSION "status +optimal \\(0\\)")
# An LP written as a QP (H = 1e-30·I): the proximal steps make it optimal at (6, 5, −10).
add_test(NAME ergolift_qp.solves_an_lp_with_a_tiny_hessian
         COMMAND ergolift-qp ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny_hessian_lp.qp)
set_tests_properties(ergolift_qp.solves_an_lp_with_a_tiny_hessian PROPERTIES
                     PASS_REGULAR_EXPRESSION "status +optimal \\(0\\).*proximal +[1-9][0-9]* steps.*\nx +6 5 -10\n")
add_test(NAME ergolift_qp.rejects_missing_file COMMAND ergolift-qp /nonexistent/problem.qp)
set_tests_properties(ergolift_qp.rejects_missing_file PROPERTIES WILL_FAIL TRUE)
