# Hardware-in-loop: the robot computer's loop (ergolift-rt) replayed on CAN traces recorded
# from simulated lifts (traces/, README.md), the cycle messages between the simulator and
# the robot computer, and the whole lift across processes over the UDP tunnel.
add_executable(hil_test hil_replay_test.cpp cycle_messages_test.cpp robot_computer_test.cpp
               robot_computer_states_test.cpp)
target_link_libraries(hil_test PRIVATE ergolift_rt ergolift_controller_paper ergolift_config
                      ergolift_sim_drives ergolift_test_heap_counter ergolift_test_rtsan GTest::gtest_main)
target_compile_definitions(hil_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
  ERGOLIFT_RT_BIN="${ERGOLIFT_TEST_LAUNCHER}$<TARGET_FILE:ergolift-rt>"
  ERGOLIFT_HIL_TRACES="${CMAKE_CURRENT_SOURCE_DIR}/traces")
add_dependencies(hil_test ergolift-rt)
gtest_discover_tests(hil_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The benchmark on a trace's own references: the robot in their first posture, every tick
# solved (exit 0; 3 when a tick failed).
add_test(NAME hil.bench_on_a_traces_references
  COMMAND ergolift-rt bench --ticks 2000
          --references ${CMAKE_CURRENT_SOURCE_DIR}/traces/lift_start/references.yaml)

# The sanitizer and cross builds stop here: what follows runs on wall-clock periods, with
# the host's programs.
if(ERGOLIFT_TEST_SET MATCHES "^(sanitize|firmware)$")
  return()
endif()

# ergolift-rt on its own clock against the simulated drives over the tunnel, and with the
# person's state from ergolift stream over DDS. Serial: the DDS tests share the loopback
# domain, and a clock measured on a busy machine says little.
add_executable(hil_realtime_test realtime_hold_test.cpp)
target_link_libraries(hil_realtime_test PRIVATE ergolift_sim_drives ergolift_platform_realtime
                      ergolift_platform_dds ergolift_gen_paper GTest::gtest_main)
target_compile_definitions(hil_realtime_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
  ERGOLIFT_RT_BIN="$<TARGET_FILE:ergolift-rt>"
  ERGOLIFT_STREAM_BIN="$<TARGET_FILE:ergolift-stream>"
  ERGOLIFT_HIL_TRACES="${CMAKE_CURRENT_SOURCE_DIR}/traces")
add_dependencies(hil_realtime_test ergolift-rt ergolift-stream)
gtest_discover_tests(hil_realtime_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)

add_executable(hil_cross_process_test cross_process_test.cpp)
target_link_libraries(hil_cross_process_test PRIVATE ergolift_sim_loop GTest::gtest_main)
target_compile_definitions(hil_cross_process_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
  ERGOLIFT_RT_BIN="$<TARGET_FILE:ergolift-rt>")
add_dependencies(hil_cross_process_test ergolift-rt)
gtest_discover_tests(hil_cross_process_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The whole pipeline on its own clocks across processes: the simulator at wall-clock time
# with the suit over DDS, ergolift stream estimating the person from it, ergolift-rt on its
# own estimates. Serial: it needs the machine's two cores to itself to keep its periods.
add_executable(hil_realtime_lift_test realtime_lift_test.cpp)
target_link_libraries(hil_realtime_lift_test PRIVATE ergolift_rt ergolift_msg_dds GTest::gtest_main)
target_compile_definitions(hil_realtime_lift_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
  ERGOLIFT_RT_BIN="$<TARGET_FILE:ergolift-rt>"
  ERGOLIFT_STREAM_BIN="$<TARGET_FILE:ergolift-stream>"
  ERGOLIFT_SIM_BIN="$<TARGET_FILE:ergolift-sim>")
add_dependencies(hil_realtime_lift_test ergolift-rt ergolift-stream ergolift-sim)
gtest_discover_tests(hil_realtime_lift_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 200 RUN_SERIAL TRUE)
