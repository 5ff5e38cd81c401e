# Test support shared by every test folder.
#
# ergolift_test_heap_counter replaces the global operator new/delete with counting versions,
# so a test can prove that a code path does not touch the heap. Link it into a test
# executable (it is a static library whose replacement operators are pulled in by the
# HeapCounter symbols the test uses).
add_library(ergolift_test_heap_counter STATIC src/heap_counter.cpp)
target_include_directories(ergolift_test_heap_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(ergolift_test_heap_counter PUBLIC cxx_std_20)

# Random feasible QP instances and control-loop-like sequences of them (QP tests, benchmark).
add_library(ergolift_test_random_qp INTERFACE)
target_include_directories(ergolift_test_random_qp INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_test_random_qp INTERFACE ergolift_core Eigen3::Eigen)
