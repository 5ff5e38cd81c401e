# The robot computer's setup: the controller's parameters for a generated scenario, from its
# generated contacts and parameters, a parameters file and the references file (read by
# shared/scenario). Runs before the loop starts (may allocate, throws) and hands the tick
# plain fixed-size parameters. Nothing here reads a URDF or generates code.
add_library(ergolift_config INTERFACE)
target_include_directories(ergolift_config INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_config INTERFACE ergolift_core ergolift_scenario)
