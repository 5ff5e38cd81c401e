# The bare-metal test image: firmware/core (rigid-body algorithms, QP, controller,
# supervisor) for the paper scenario, freestanding on a Cortex-M7 (toolchains/arm-none-eabi.cmake),
# with no heap, no exceptions, no RTTI. A project of its own: the top-level one brings the
# host side (readers, NLopt, MuJoCo), which needs an OS. The build machine's programs write
# what the image compiles in: ergolift-codegen the kernels, ergolift-baremetal-scene
# (tests/baremetal) the scene. .ci/cross-arm-none-eabi builds it, runs it under
# qemu-system-arm and compares its torques with the build machine's.
#   cmake -S firmware/baremetal --preset arm-none-eabi    (CMakePresets.json here: into
#   build-arm-none-eabi/, with the programs of build/bin; -DERGOLIFT_HOST_BIN=… for others)
cmake_minimum_required(VERSION 3.25)
project(ergolift_baremetal LANGUAGES CXX)

if(NOT CMAKE_CROSSCOMPILING OR NOT ERGOLIFT_ARM_CPU_FLAGS)
  message(FATAL_ERROR "firmware/baremetal builds for the target only: --toolchain toolchains/arm-none-eabi.cmake")
endif()
add_compile_options(${ERGOLIFT_ARM_CPU_FLAGS})
add_link_options(${ERGOLIFT_ARM_CPU_FLAGS})
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# -O2, for speed; -Os would save 12 % of the flash (314 KB instead of 356 KB, measured) and
# builds the controller no faster.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

get_filename_component(ERGOLIFT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(ERGOLIFT_HOST_BIN "${ERGOLIFT_ROOT}/build/bin" CACHE PATH
    "A native build's bin/ with ergolift-codegen and ergolift-baremetal-scene")
set(ERGOLIFT_CODEGEN ${ERGOLIFT_HOST_BIN}/ergolift-codegen)
set(ERGOLIFT_SCENE_WRITER ${ERGOLIFT_HOST_BIN}/ergolift-baremetal-scene)
set(ERGOLIFT_CORE ergolift_core)
include(${ERGOLIFT_ROOT}/toolchains/HostPrograms.cmake)
ergolift_require_host_programs(ergolift-codegen ergolift-baremetal-scene)

find_program(ERGOLIFT_ARM_SIZE arm-none-eabi-size REQUIRED)

# Freestanding: no exceptions or RTTI anywhere; Eigen refuses to allocate (in a debug build:
# with NDEBUG its check is compiled out, and the linker script's is what holds); each
# function and object in its own section so that the link keeps only what the image calls.
# -Wno-psabi: GCC's note that passing Eigen's types by value changed in GCC 7.1, about code
# that is never linked against anything older.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-psabi -fno-exceptions -fno-rtti
                    -ffunction-sections -fdata-sections -fno-threadsafe-statics)
add_compile_definitions(EIGEN_NO_MALLOC)

# Eigen is header-only and the same for every target: the build machine's, outside newlib's root.
find_package(Eigen3 3.4 REQUIRED NO_MODULE NO_CMAKE_FIND_ROOT_PATH)

# The headers of shared/ that the core includes (the top-level ergolift_shared, without the
# readers and messages beside it, which need an OS).
add_library(ergolift_shared INTERFACE)
target_include_directories(ergolift_shared INTERFACE ${ERGOLIFT_ROOT}/shared/include)
target_link_libraries(ergolift_shared INTERFACE Eigen3::Eigen)
add_subdirectory(${ERGOLIFT_ROOT}/firmware/core ${CMAKE_BINARY_DIR}/core)

include(${ERGOLIFT_ROOT}/codegen/ErgoliftGenerate.cmake)
ergolift_generate(NAME paper SCENARIO ${ERGOLIFT_ROOT}/models/scenarios/paper.yaml CONTROLLER)

set(scene_header ${CMAKE_BINARY_DIR}/generated/baremetal/ergolift/baremetal/scene.hpp)
add_custom_command(
  OUTPUT ${scene_header}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/generated/baremetal/ergolift/baremetal
  COMMAND ${ERGOLIFT_SCENE_WRITER} header ${scene_header}
  DEPENDS ${ERGOLIFT_SCENE_WRITER} ${ERGOLIFT_ROOT}/models/scenarios/paper.yaml
  COMMENT "Writing the standing scene the image compiles in"
  VERBATIM)

add_executable(ergolift-baremetal src/main.cpp src/startup.cpp src/newlib_stubs.cpp ${scene_header})
set_target_properties(ergolift-baremetal PROPERTIES SUFFIX .elf)
target_include_directories(ergolift-baremetal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                      ${CMAKE_BINARY_DIR}/generated/baremetal)
target_link_libraries(ergolift-baremetal PRIVATE ergolift_controller_paper)
set(linker_script ${CMAKE_CURRENT_SOURCE_DIR}/src/mps2-an500.ld)
# No crt0 (startup.cpp is the reset handler); newlib for libm and the string functions only.
target_link_options(ergolift-baremetal PRIVATE -nostartfiles -T ${linker_script} -Wl,--gc-sections
                    -Wl,-Map=${CMAKE_BINARY_DIR}/ergolift-baremetal.map -Wl,--print-memory-usage)
set_property(TARGET ergolift-baremetal APPEND PROPERTY LINK_DEPENDS ${linker_script})
add_custom_command(TARGET ergolift-baremetal POST_BUILD
                   COMMAND ${ERGOLIFT_ARM_SIZE} $<TARGET_FILE:ergolift-baremetal>
                   VERBATIM)
