cmake_minimum_required(VERSION 3.25)
project(ergolift VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Human-robot collaborative payload lifting: kernels, controller, robot loop (BSD-3-Clause)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tuning for the machine the build runs on. Off for cross builds (toolchains/ turn it off).
option(ERGOLIFT_NATIVE "Tune for the build machine (-march=native)" ON)
option(ERGOLIFT_BUILD_TESTS "Build tests and benchmarks" ON)
# Only the robot computer's side, for cross builds (toolchains/): firmware/, shared/ and the
# firmware's tests (ERGOLIFT_TEST_SET=firmware); not the generator nor the host programs and
# their libraries (NLopt, MuJoCo...). The build machine's generator and ergolift-can-plan,
# from ERGOLIFT_HOST_BIN, write the kernels and the drives' table.
option(ERGOLIFT_FIRMWARE_ONLY "Build only the robot computer's side (cross builds)" OFF)
# The readers' libFuzzer fuzzers with AddressSanitizer and UndefinedBehaviorSanitizer, in a
# tree of their own built with clang (.ci/fuzz): every library is instrumented for them.
option(ERGOLIFT_FUZZ "Build the fuzzers of every reader (clang, libFuzzer)" OFF)
# "all" every test; "sanitize" the unit, parser and HIL tests the sanitizer build runs;
# "firmware" those of them that test the robot computer's side (cross builds).
set(ERGOLIFT_TEST_SET "all" CACHE STRING "Which tests to build: all, sanitize or firmware")
set_property(CACHE ERGOLIFT_TEST_SET PROPERTY STRINGS all sanitize firmware)
if(NOT ERGOLIFT_TEST_SET MATCHES "^(all|sanitize|firmware)$")
  message(FATAL_ERROR "ERGOLIFT_TEST_SET: expected all, sanitize or firmware, got '${ERGOLIFT_TEST_SET}'")
endif()
if(ERGOLIFT_FIRMWARE_ONLY AND NOT ERGOLIFT_TEST_SET STREQUAL "firmware")
  message(FATAL_ERROR "ERGOLIFT_FIRMWARE_ONLY builds only the tests of ERGOLIFT_TEST_SET=firmware")
endif()
# Where the third-party reference models live (read-only, never copied into the repository).
set(ERGOLIFT_REFERENCE_DIR "${CMAKE_SOURCE_DIR}/../shared/reference" CACHE PATH
    "Folder with the reference models used by the validation tests")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra -Wpedantic)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(ERGOLIFT_NATIVE AND NOT CMAKE_CROSSCOMPILING)
  add_compile_options(-march=native)
endif()
# GCC 12's x86 intrinsics warn about their own deliberately uninitialised vectors wherever
# Eigen inlines them; included first under a pragma, only those headers' locations are quiet.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13
   AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options("SHELL:-include ${CMAKE_SOURCE_DIR}/toolchains/gcc12-x86-intrinsics.hpp")
endif()

if(ERGOLIFT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ERGOLIFT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Line tables are what the sanitizers' reports need, at a fraction of -g's build time.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(NOT ERGOLIFT_FIRMWARE_ONLY)
  find_package(urdfdom REQUIRED)
endif()
find_package(yaml-cpp REQUIRED)

if(ERGOLIFT_FIRMWARE_ONLY)
  # The programs that run at build time are the build machine's, never the target's.
  set(ERGOLIFT_HOST_BIN "${CMAKE_SOURCE_DIR}/build/bin" CACHE PATH
      "A native build's bin/ with ergolift-codegen and ergolift-can-plan")
  set(ERGOLIFT_CODEGEN ${ERGOLIFT_HOST_BIN}/ergolift-codegen)
  set(ERGOLIFT_CORE ergolift_core)
  set(ERGOLIFT_CAN_PLAN ${ERGOLIFT_HOST_BIN}/ergolift-can-plan)
  include(toolchains/HostPrograms.cmake)
  ergolift_require_host_programs(ergolift-codegen ergolift-can-plan)
endif()

include(codegen/AddSubdirectories.cmake)
include(codegen/ErgoliftGenerate.cmake)

add_subdirectory(shared)
if(NOT ERGOLIFT_FIRMWARE_ONLY)
  add_subdirectory(codegen)
endif()
add_subdirectory(firmware)
if(NOT ERGOLIFT_FIRMWARE_ONLY)
  add_subdirectory(host)
endif()
add_subdirectory(models)

if(ERGOLIFT_FIRMWARE_ONLY)
  # The robot computer's programs; the CMake package is the build machine's (its generator).
  add_custom_target(ergolift_programs DEPENDS ergolift-rt ergolift-can-plan)
  include(GNUInstallDirs)
  install(TARGETS ergolift-rt ergolift-can-plan)
  if(ERGOLIFT_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  return()
endif()

# Every program of build/bin/ and nothing else: what the main job builds (.ci/main).
add_custom_target(ergolift_programs DEPENDS ergolift ergolift-sim ergolift-plan ergolift-stream
                  ergolift-human ergolift-qp ergolift-codegen ergolift-rt ergolift-can-plan)

# cmake --install: the programs, the kernels' headers and the generator, and the CMake
# package (find_package(ergolift), ergolift_generate()); examples/own-robot uses nothing else.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ergolift ergolift-sim ergolift-plan ergolift-stream ergolift-human ergolift-qp
                ergolift-rt ergolift-can-plan)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
set(ERGOLIFT_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ergolift)
install(EXPORT ergoliftTargets NAMESPACE ergolift:: DESTINATION ${ERGOLIFT_PACKAGE_DIR})
configure_package_config_file(codegen/ergoliftConfig.cmake.in ${CMAKE_BINARY_DIR}/ergoliftConfig.cmake
                              INSTALL_DESTINATION ${ERGOLIFT_PACKAGE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ergoliftConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/ergoliftConfig.cmake ${CMAKE_BINARY_DIR}/ergoliftConfigVersion.cmake
              codegen/ErgoliftGenerate.cmake
        DESTINATION ${ERGOLIFT_PACKAGE_DIR})

if(ERGOLIFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(ERGOLIFT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
