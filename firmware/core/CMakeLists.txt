# The computation of a tick: header-only, fixed-size, no heap, no exceptions, no I/O.
# include/ergolift/: rbd/ (rigid-body algorithms on the generated models), qp/ (the dense
# QP solver), control/ (the collaborative controller and its tasks), can/ (CANopen and CiA
# 402), estimation/ (the robot's floating base and the box from its own sensors).
add_library(ergolift_core INTERFACE)
target_include_directories(ergolift_core INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:include>)
target_compile_features(ergolift_core INTERFACE cxx_std_20)
set_target_properties(ergolift_core PROPERTIES EXPORT_NAME core)
install(TARGETS ergolift_core EXPORT ergoliftTargets)
install(DIRECTORY include/ DESTINATION include)
target_link_libraries(ergolift_core INTERFACE ergolift_shared Eigen3::Eigen)

# glibc's vector math library: the joint trigonometry of forward kinematics
# (rbd/joint_trigonometry.hpp) calls it on x86-64 with AVX2.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  find_library(ERGOLIFT_LIBMVEC mvec REQUIRED)
  target_link_libraries(ergolift_core INTERFACE ${ERGOLIFT_LIBMVEC})
endif()
