# MuJoCo models built from the model IR (never from meshes): the oracle for the generated
# kernels and the base of the simulated world.
find_package(mujoco REQUIRED)

add_library(ergolift_mjcf STATIC
  src/mjcf_builder.cpp
  src/mujoco_model.cpp)
target_include_directories(ergolift_mjcf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_mjcf PUBLIC ergolift_codegen_lib mujoco::mujoco Eigen3::Eigen)
