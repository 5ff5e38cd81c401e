# bench_kernels: the generated kernels side by side with MuJoCo 2.2.2 on the same models.
# Models: the reference iCub 3 (22 driven) and human (31 driven) of tests/oracle, and the
# project's robot and human of models/scenarios/paper.yaml once its human model exists.
set(bench_scenarios reference)
set(ERGOLIFT_BENCH_DEFINES
  "#define ERGOLIFT_BENCH_REFERENCE_SCENARIO \"${CMAKE_BINARY_DIR}/tests/oracle/scenarios/reference.yaml\"")
file(GLOB ergolift_human_urdfs ${CMAKE_SOURCE_DIR}/models/humans/*.urdf)
if(TARGET ergolift_gen_paper AND ergolift_human_urdfs)
  list(APPEND bench_scenarios paper)
  string(APPEND ERGOLIFT_BENCH_DEFINES
    "\n#define ERGOLIFT_BENCH_PAPER_SCENARIO \"${CMAKE_SOURCE_DIR}/models/scenarios/paper.yaml\"")
endif()
set(ERGOLIFT_BENCH_INCLUDES "")
set(ERGOLIFT_BENCH_AGENTS "")
foreach(scenario IN LISTS bench_scenarios)
  foreach(agent IN LISTS ERGOLIFT_GENERATED_AGENTS)
    string(APPEND ERGOLIFT_BENCH_INCLUDES "#include \"ergolift/gen/${scenario}/${agent}/model.hpp\"\n")
    string(APPEND ERGOLIFT_BENCH_AGENTS
      "ERGOLIFT_ORACLE_AGENT(${scenario}_${agent}, ergolift::gen::${scenario}::${agent}, \"\", \"${agent}\");\n")
  endforeach()
endforeach()
configure_file(bench_scenarios.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/bench_scenarios.hpp @ONLY)

add_executable(bench_kernels bench_kernels.cpp)
target_include_directories(bench_kernels PRIVATE ${CMAKE_CURRENT_BINARY_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/../../oracle)
target_link_libraries(bench_kernels PRIVATE ergolift_mjcf ergolift_codegen_lib
  benchmark::benchmark)
foreach(scenario IN LISTS bench_scenarios)
  target_link_libraries(bench_kernels PRIVATE ergolift_gen_${scenario})
endforeach()
# A very short smoke run: that every benchmark starts and the reporter works.
add_test(NAME bench_kernels_smoke
  COMMAND bench_kernels --benchmark_min_time=0.0001 --benchmark_filter=reference_coupled)
