# Configuration readers for the robot computer: they run before the loop starts (they read
# files and may allocate) and hand the tick plain fixed-size parameters.
add_library(ergolift_config STATIC src/references.cpp)
target_include_directories(ergolift_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_config PUBLIC ergolift_core ergolift_codegen_lib PRIVATE yaml-cpp)
