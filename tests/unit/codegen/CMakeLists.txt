add_executable(codegen_test bad_input_test.cpp model_ir_test.cpp)
target_link_libraries(codegen_test PRIVATE ergolift_codegen_lib urdfdom::urdfdom_model
                      GTest::gtest_main)
target_compile_definitions(codegen_test PRIVATE ${ERGOLIFT_TEST_DEFINITIONS}
                           ERGOLIFT_CODEGEN_BIN="$<TARGET_FILE:ergolift-codegen>")
add_dependencies(codegen_test ergolift-codegen)
gtest_discover_tests(codegen_test)
