# `ergolift sim`: the paper scenario's controller in closed loop with the simulated world.
add_library(ergolift_sim_loop STATIC src/human_motion.cpp src/mcap_log.cpp src/measures.cpp src/paper_simulation.cpp src/plots.cpp
            src/run_sim.cpp)
target_include_directories(ergolift_sim_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_sim_loop PUBLIC ergolift_sim_world ergolift_controller_paper
                      ergolift_config ergolift_codegen_lib ergolift_sim_drives ergolift_rt
                      ergolift_platform_realtime ergolift_stream ergolift_suit_dds
                      PRIVATE yaml-cpp)
target_compile_definitions(ergolift_sim_loop PRIVATE
  ERGOLIFT_DEFAULT_SCENARIO="${CMAKE_SOURCE_DIR}/models/scenarios/paper.yaml")

add_executable(ergolift-sim src/main.cpp)
target_link_libraries(ergolift-sim PRIVATE ergolift_sim_loop)
