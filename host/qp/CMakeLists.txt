# QP instances as text files (see README.md) and the ergolift-qp program that solves one.
add_library(ergolift_qp_file STATIC src/problem_file.cpp)
target_include_directories(ergolift_qp_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_qp_file PUBLIC ergolift_core Eigen3::Eigen PRIVATE ergolift_scenario)

add_executable(ergolift-qp src/ergolift_qp_main.cpp)
target_link_libraries(ergolift-qp PRIVATE ergolift_qp_file ergolift_core)
