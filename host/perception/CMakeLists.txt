# Perception: recordings of the inertial suit and the force shoes (text format, Xsens MVNX),
# synthetic recordings from a model, and the dynamical inverse kinematics (header-only,
# templated on a generated model).
find_package(tinyxml2 REQUIRED)

add_library(ergolift_perception STATIC
  src/recording.cpp
  src/sample_checks.cpp
  src/mvnx.cpp)
target_include_directories(ergolift_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_perception PUBLIC ergolift_core ergolift_shared Eigen3::Eigen
  PRIVATE ergolift_scenario tinyxml2::tinyxml2)
