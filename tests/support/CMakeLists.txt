# Test support shared by every test folder.
#
# ergolift_test_heap_counter: the heap counter of shared/heap_counter under the tests' name
# (header ergolift/test/heap_counter.hpp).
add_library(ergolift_test_heap_counter INTERFACE)
target_include_directories(ergolift_test_heap_counter INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_test_heap_counter INTERFACE ergolift_heap_counter)

# Random feasible QP instances and control-loop-like sequences of them (QP tests, benchmark).
add_library(ergolift_test_random_qp INTERFACE)
target_include_directories(ergolift_test_random_qp INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_test_random_qp INTERFACE ergolift_core Eigen3::Eigen)
