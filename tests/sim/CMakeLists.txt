# Closed-loop acceptance: the paper scenario's controller with the simulated world.
add_executable(sim_acceptance_test sim_acceptance_test.cpp)
target_link_libraries(sim_acceptance_test PRIVATE ergolift_sim_loop GTest::gtest_main)
target_compile_definitions(sim_acceptance_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
gtest_discover_tests(sim_acceptance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The simulator's MCAP log read back by an independent reader: @mcap/core under node, both
# installed by .ci/setup (npm into ERGOLIFT_NODE_MODULES).
set(ERGOLIFT_NODE_MODULES "/opt/ergolift/node_modules" CACHE PATH "node modules with @mcap/core")
find_program(ERGOLIFT_NODE node)
add_test(NAME sim_mcap.read_back_by_mcap_core
         COMMAND sh -c "\"$0\" --duration 0.2 --no-plots --out \"$1\" > /dev/null && \"$2\" \"$3\" \"$1\""
                 $<TARGET_FILE:ergolift-sim> ${CMAKE_CURRENT_BINARY_DIR}/mcap_run ${ERGOLIFT_NODE}
                 ${CMAKE_CURRENT_SOURCE_DIR}/mcap/read_log.js)
set_tests_properties(sim_mcap.read_back_by_mcap_core PROPERTIES
                     ENVIRONMENT NODE_PATH=${ERGOLIFT_NODE_MODULES} TIMEOUT 120)

# The same closed loop on the reference models of ../shared/reference (iCub 3, the 48-DoF
# human, the authors' box): the controller test's scenario and its compiled controller.
add_executable(sim_reference_test sim_reference_test.cpp)
target_link_libraries(sim_reference_test PRIVATE ergolift_sim_loop ergolift_controller_control_reference
                      GTest::gtest_main)
target_compile_definitions(sim_reference_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
  ERGOLIFT_CONTROL_REFERENCE_SCENARIO="${CMAKE_BINARY_DIR}/tests/unit/control/control_reference.yaml")
gtest_discover_tests(sim_reference_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The sim's reader of the planner's references files, and a hold at a planned posture.
add_executable(sim_planned_postures_test planned_postures_test.cpp)
target_link_libraries(sim_planned_postures_test PRIVATE ergolift_sim_loop ergolift_plan_command GTest::gtest_main)
target_compile_definitions(sim_planned_postures_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
gtest_discover_tests(sim_planned_postures_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The fault suite: every fault of `ergolift sim --inject` in both motions, with the robot
# computer and its supervisor in the loop.
add_executable(sim_fault_injection_test fault_injection_test.cpp)
target_link_libraries(sim_fault_injection_test PRIVATE ergolift_sim_loop GTest::gtest_main)
target_compile_definitions(sim_fault_injection_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
gtest_discover_tests(sim_fault_injection_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The long run, short (a dozen varied cycles; ergolift sim --motion cycles:400 is the hour).
add_executable(sim_long_run_test long_run_test.cpp)
target_link_libraries(sim_long_run_test PRIVATE ergolift_sim_loop GTest::gtest_main)
target_compile_definitions(sim_long_run_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
gtest_discover_tests(sim_long_run_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
