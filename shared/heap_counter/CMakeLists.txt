# Counts every heap allocation of the process at the C allocator (malloc and its family),
# which operator new, Eigen and every library reach. Link it into a program to measure
# allocations per tick (ergolift-rt) or to prove a path allocation-free (tests).
add_library(ergolift_heap_counter STATIC src/heap_counter.cpp)
target_include_directories(ergolift_heap_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
