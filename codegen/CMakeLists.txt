# ergolift-codegen: scenario + URDFs -> model IR -> fixed-size C++ kernels.
add_library(ergolift_codegen_lib STATIC
  src/scenario.cpp
  src/model_ir.cpp
  src/ir_builder.cpp
  src/emitter.cpp
  src/summary.cpp)
target_include_directories(ergolift_codegen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_codegen_lib PUBLIC ergolift_core Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model yaml-cpp)

add_executable(ergolift-codegen src/main.cpp)
target_link_libraries(ergolift-codegen PRIVATE ergolift_codegen_lib)
