# bench_qp: cold and warm-started solve times of the dense QP solver at the size of the
# controller's QP on the paper scenario (from the generated scenario: ergolift_gen_paper).
add_executable(bench_qp bench_qp.cpp)
target_link_libraries(bench_qp PRIVATE ergolift_core ergolift_gen_paper ergolift_test_random_qp
                      benchmark::benchmark)

# A few ticks only, to prove that it runs and writes JSON (timings are not checked).
add_test(NAME bench_qp.smoke COMMAND bench_qp --ticks 20 --json)
set_tests_properties(bench_qp.smoke PROPERTIES PASS_REGULAR_EXPRESSION "\"median_us\"")
