# ergolift-human: writes a 29-DoF human URDF of simple shapes from de Leva's (1996)
# anthropometric tables for a given stature, body mass and sex.
add_library(ergolift_anthropometry STATIC src/human_model.cpp)
target_include_directories(ergolift_anthropometry PUBLIC include)
target_compile_features(ergolift_anthropometry PUBLIC cxx_std_20)

add_executable(ergolift-human src/main.cpp)
target_link_libraries(ergolift-human PRIVATE ergolift_anthropometry ergolift_scenario)

# The output must not depend on the compiler or the target: no fused multiply-adds.
target_compile_options(ergolift_anthropometry PRIVATE -ffp-contract=off)
