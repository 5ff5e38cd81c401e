# The computation of a tick: header-only, fixed-size, no heap, no exceptions, no I/O.
add_library(ergolift_core INTERFACE)
target_include_directories(ergolift_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_core INTERFACE ergolift_shared Eigen3::Eigen)
