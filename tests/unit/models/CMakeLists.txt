# Model tests: the committed URDFs (robot, box, human) and the ergolift-human generator.
add_executable(test_models test_model_files.cpp test_human_generator.cpp)
target_link_libraries(test_models PRIVATE urdfdom::urdfdom_model Eigen3::Eigen GTest::gtest_main)
target_compile_definitions(test_models PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
                           ERGOLIFT_HUMAN_EXE="$<TARGET_FILE:ergolift-human>")
add_dependencies(test_models ergolift-human)
gtest_discover_tests(test_models)
