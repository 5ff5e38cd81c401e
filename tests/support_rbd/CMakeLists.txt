# Model-generic checks of the rigid-body algorithms against finite differences of forward
# kinematics (header-only); used by the unit tests and by the oracle tests on generated models.
add_library(ergolift_rbd_checks INTERFACE)
target_include_directories(ergolift_rbd_checks INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_rbd_checks INTERFACE ergolift_core ergolift_shared Eigen3::Eigen)
