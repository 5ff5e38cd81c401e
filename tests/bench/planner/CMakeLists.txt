# bench_planner: cold and warm-started postures and the whole sweep on the paper scenario.
add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE ergolift_planner ergolift_gen_paper benchmark::benchmark)
target_compile_definitions(bench_planner PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})

# A short run only, to prove that it runs and writes JSON (timings are not checked).
add_test(NAME bench_planner.smoke
         COMMAND bench_planner --heights 2 --json --benchmark_filter=BM_Evaluate|BM_Warm)
set_tests_properties(bench_planner.smoke PROPERTIES PASS_REGULAR_EXPRESSION "\"residual_max\"")
