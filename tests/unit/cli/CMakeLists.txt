# Every program's command line: --help on stdout with exit 0, and bad arguments as one line
# naming the option and the value, an exit status other than zero and no file written.
add_executable(programs_test programs_test.cpp)
target_link_libraries(programs_test PRIVATE GTest::gtest_main)
target_compile_definitions(programs_test PRIVATE
  ERGOLIFT_BIN="$<TARGET_FILE:ergolift>"
  ERGOLIFT_PLAN_BIN="$<TARGET_FILE:ergolift-plan>"
  ERGOLIFT_SIM_BIN="$<TARGET_FILE:ergolift-sim>"
  ERGOLIFT_HUMAN_BIN="$<TARGET_FILE:ergolift-human>"
  ERGOLIFT_QP_BIN="$<TARGET_FILE:ergolift-qp>"
  ERGOLIFT_STREAM_BIN="$<TARGET_FILE:ergolift-stream>"
  ERGOLIFT_RT_BIN="$<TARGET_FILE:ergolift-rt>"
  ERGOLIFT_CAN_PLAN_BIN="$<TARGET_FILE:ergolift-can-plan>"
  ERGOLIFT_CODEGEN_BIN="$<TARGET_FILE:ergolift-codegen>")
gtest_discover_tests(programs_test)
