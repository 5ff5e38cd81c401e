cmake_minimum_required(VERSION 3.25)
project(ergolift VERSION 0.1.0 LANGUAGES CXX)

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
# The readers' libFuzzer fuzzers with AddressSanitizer and UndefinedBehaviorSanitizer, in a
# tree of their own built with clang (.ci/fuzz): every library is instrumented for them.
option(ERGOLIFT_FUZZ "Build the fuzzers of every reader (clang, libFuzzer)" OFF)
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

if(ERGOLIFT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ERGOLIFT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)

include(codegen/AddSubdirectories.cmake)
include(codegen/ErgoliftGenerate.cmake)

add_subdirectory(shared)
add_subdirectory(codegen)
add_subdirectory(firmware)
add_subdirectory(host)
add_subdirectory(models)

if(ERGOLIFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(ERGOLIFT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
