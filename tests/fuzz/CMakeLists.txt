# libFuzzer fuzzers of every reader, with AddressSanitizer and UndefinedBehaviorSanitizer.
# Built in their own tree with clang and -DERGOLIFT_FUZZ=ON (.ci/fuzz); run.sh runs each
# from its seed corpus (the project's own valid files) for a bounded time.
if(NOT ERGOLIFT_FUZZ)
  return()
endif()

set(ERGOLIFT_FUZZERS "")
function(ergolift_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE
    ERGOLIFT_PAPER_SCENARIO="${CMAKE_SOURCE_DIR}/models/scenarios/paper.yaml")
  set(ERGOLIFT_FUZZERS ${ERGOLIFT_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

ergolift_fuzzer(fuzz_candump ergolift_platform_can)
ergolift_fuzzer(fuzz_qp_file ergolift_qp_file)
ergolift_fuzzer(fuzz_urdf ergolift_codegen_lib)
ergolift_fuzzer(fuzz_yaml_readers ergolift_scenario ergolift_platform_can)
ergolift_fuzzer(fuzz_can_frames ergolift_platform_can)
ergolift_fuzzer(fuzz_cycle_messages ergolift_rt)
ergolift_fuzzer(fuzz_human_state ergolift_shared)
ergolift_fuzzer(fuzz_cycles_csv ergolift_rt)
ergolift_fuzzer(fuzz_mvnx ergolift_perception)
ergolift_fuzzer(fuzz_recording ergolift_perception)
add_custom_target(ergolift_fuzzers DEPENDS ${ERGOLIFT_FUZZERS})
