# Human-state stream tests: the lock-free hand-off and the tick-side monitor; DDS between
# processes on loopback (ergolift-stream publishing, the robot-side reader here); rejection
# of out-of-range samples; the command line's errors; the suit's raw samples over DDS.
# The robot-side reader (added here if firmware/platform has not added it).
if(NOT TARGET ergolift_platform_dds)
  add_subdirectory(${PROJECT_SOURCE_DIR}/firmware/platform/dds ${PROJECT_BINARY_DIR}/firmware/platform/dds)
endif()

add_executable(test_stream_handoff handoff_test.cpp)
target_link_libraries(test_stream_handoff PRIVATE ergolift_platform_dds ergolift_test_heap_counter
  GTest::gtest_main)
gtest_discover_tests(test_stream_handoff)

add_executable(test_stream_dds dds_test.cpp)
target_link_libraries(test_stream_dds PRIVATE ergolift_platform_dds ergolift_perception
  ergolift_gen_paper GTest::gtest_main)
target_compile_definitions(test_stream_dds PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
  ERGOLIFT_STREAM_EXE="$<TARGET_FILE:ergolift-stream>")
add_dependencies(test_stream_dds ergolift-stream)
# DDS tests share the loopback domain: run them one at a time.
gtest_discover_tests(test_stream_dds PROPERTIES RUN_SERIAL TRUE)

# The suit's frames put back together from their topics (no DDS).
add_executable(test_stream_suit_assembler suit_frame_assembler_test.cpp)
target_link_libraries(test_stream_suit_assembler PRIVATE ergolift_suit_dds GTest::gtest_main)
gtest_discover_tests(test_stream_suit_assembler)

# The suit and the shoes over DDS: publisher → subscriber in one process, and
# ergolift-stream --input dds estimating what this process publishes.
add_executable(test_stream_suit_dds suit_dds_test.cpp)
target_link_libraries(test_stream_suit_dds PRIVATE ergolift_suit_dds ergolift_platform_dds ergolift_perception
  ergolift_gen_paper GTest::gtest_main)
target_compile_definitions(test_stream_suit_dds PRIVATE ERGOLIFT_STREAM_EXE="$<TARGET_FILE:ergolift-stream>")
add_dependencies(test_stream_suit_dds ergolift-stream)
gtest_discover_tests(test_stream_suit_dds PROPERTIES RUN_SERIAL TRUE)
