# ergolift-codegen: scenario + URDFs -> model IR -> fixed-size C++ kernels.
# It stands alone: it reads scenarios through shared/scenario and knows the runtime contract
# (shared/include/ergolift/contract), and links nothing of firmware/.
find_package(tinyxml2 REQUIRED)
add_library(ergolift_codegen_lib STATIC
  src/model_ir.cpp
  src/ir_builder.cpp
  src/urdf_text_check.cpp
  src/emitter.cpp
  src/summary.cpp)
target_include_directories(ergolift_codegen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_codegen_lib PUBLIC ergolift_scenario ergolift_shared Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2)

add_executable(ergolift-codegen src/main.cpp)
target_link_libraries(ergolift-codegen PRIVATE ergolift_codegen_lib)
set_target_properties(ergolift-codegen PROPERTIES EXPORT_NAME codegen)
install(TARGETS ergolift-codegen EXPORT ergoliftTargets)
