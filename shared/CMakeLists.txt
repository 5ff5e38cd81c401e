# Code both sides use: header-only, nothing here allocates in anything the tick calls.
add_library(ergolift_shared INTERFACE)
target_include_directories(ergolift_shared INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_shared INTERFACE Eigen3::Eigen)

add_subdirectory(heap_counter)
add_subdirectory(msg)
