# Perception tests: recordings, MVNX, sample checks, dynamical IK on the project's 29-DoF
# human (kernels of the paper scenario) and on the reference humanSubject03_48dof.urdf
# (31 driven joints, kernels generated here from the reference folder); what the simulated
# suit and shoes measure.
configure_file(perception_reference.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/perception_reference.yaml @ONLY)
ergolift_generate(NAME perception_reference
                  SCENARIO ${CMAKE_CURRENT_BINARY_DIR}/perception_reference.yaml AGENTS human)

add_executable(test_perception_io recording_test.cpp mvnx_test.cpp)
target_link_libraries(test_perception_io PRIVATE ergolift_perception ergolift_gen_paper
  GTest::gtest_main)
target_compile_definitions(test_perception_io PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
gtest_discover_tests(test_perception_io)

add_executable(test_perception_ik ik_test.cpp)
target_link_libraries(test_perception_ik PRIVATE ergolift_perception ergolift_gen_paper
  ergolift_gen_perception_reference ergolift_test_heap_counter GTest::gtest_main)
target_compile_definitions(test_perception_ik PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
gtest_discover_tests(test_perception_ik)

add_executable(test_perception_suit suit_measurement_test.cpp)
target_link_libraries(test_perception_suit PRIVATE ergolift_perception ergolift_gen_paper GTest::gtest_main)
gtest_discover_tests(test_perception_suit)
