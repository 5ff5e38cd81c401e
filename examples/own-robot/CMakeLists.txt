# A project of its own that uses ergolift's installed package, nothing of its source tree:
# it generates the fixed-size kernels of a robot from that robot's URDF and builds a program
# that evaluates them. Configure with the package's prefix and the robot's URDF:
#   cmake -S examples/own-robot -B build-own -DCMAKE_PREFIX_PATH=PREFIX -DROBOT_URDF=FILE
cmake_minimum_required(VERSION 3.25)
project(own_robot LANGUAGES CXX)

find_package(ergolift 0.1 REQUIRED)

set(ROBOT_URDF "" CACHE FILEPATH "The robot's URDF (iCubGazeboV3.urdf of ../shared/reference for the example)")
if(NOT EXISTS "${ROBOT_URDF}")
  message(FATAL_ERROR "ROBOT_URDF: no such file: '${ROBOT_URDF}'")
endif()
configure_file(own_robot.yaml.in ${CMAKE_CURRENT_BINARY_DIR}/own_robot.yaml @ONLY)
ergolift_generate(NAME own_robot SCENARIO ${CMAKE_CURRENT_BINARY_DIR}/own_robot.yaml AGENTS robot)

add_executable(own_robot_kernels main.cpp)
target_link_libraries(own_robot_kernels PRIVATE ergolift_gen_own_robot)
