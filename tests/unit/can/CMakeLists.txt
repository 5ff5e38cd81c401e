# CAN: the drive protocol (codec, CiA 402 state machine, master against simulated drives)
# and the Linux side (transports, candump log, drives configuration, bus plan).
add_executable(test_can_protocol
  cia402_test.cpp
  codec_test.cpp
  master_test.cpp
  simulated_drive_test.cpp
  drive_bus_test.cpp)
target_link_libraries(test_can_protocol PRIVATE ergolift_core ergolift_sim_drives ergolift_rt
                      ergolift_platform_can ergolift_test_heap_counter GTest::gtest_main)
target_compile_definitions(test_can_protocol PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
gtest_discover_tests(test_can_protocol DISCOVERY_TIMEOUT 60)

add_executable(test_can_platform
  candump_log_test.cpp
  transport_test.cpp
  drives_config_test.cpp
  bus_plan_test.cpp
  socketcan_channels_test.cpp)
target_link_libraries(test_can_platform PRIVATE ergolift_platform_can ergolift_sim_drives
                      ergolift_test_heap_counter GTest::gtest_main)
target_compile_definitions(test_can_platform PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
                           ERGOLIFT_CAN_PLAN_BIN="${ERGOLIFT_TEST_LAUNCHER}$<TARGET_FILE:ergolift-can-plan>")
add_dependencies(test_can_platform ergolift-can-plan)
gtest_discover_tests(test_can_platform DISCOVERY_TIMEOUT 60)
