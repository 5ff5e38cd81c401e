# The simulated world of `ergolift sim`: the robot and the box in MuJoCo, built from the
# model IR and the scenario (never from meshes), with the person's hands as mocap bodies.
add_library(ergolift_sim_world STATIC src/world.cpp)
target_include_directories(ergolift_sim_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_sim_world PUBLIC ergolift_mjcf ergolift_codegen_lib)
