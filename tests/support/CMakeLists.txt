# Test support shared by every test folder.
#
# ergolift_test_heap_counter: the heap counter of shared/heap_counter under the tests' name
# (header ergolift/test/heap_counter.hpp).
add_library(ergolift_test_heap_counter INTERFACE)
target_include_directories(ergolift_test_heap_counter INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_test_heap_counter INTERFACE ergolift_heap_counter)

# Random feasible QP instances and control-loop-like sequences of them (QP tests, benchmark).
add_library(ergolift_test_random_qp INTERFACE)
target_include_directories(ergolift_test_random_qp INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_test_random_qp INTERFACE ergolift_core Eigen3::Eigen)

# RealtimeSanitizer's runtime (LLVM compiler-rt; Debian 12: libclang-rt-22-dev, which
# .ci/setup installs), linked whole into the tests that run the controller's tick, the
# supervisor's step and the robot computer's cycle: inside their RealtimeScope
# (firmware/core/include/ergolift/safety/realtime_scope.hpp) an allocation, a free, a lock or
# a blocking system call ends the test with the report and its stack.
option(ERGOLIFT_RTSAN "Run the real-time tests under RealtimeSanitizer's runtime" ON)
find_package(Threads REQUIRED)
add_library(ergolift_test_rtsan INTERFACE)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=realtime")
  # clang's RealtimeSanitizer build (.ci/rtsan): the driver links the runtime into every
  # program; the tests only need to know it is there.
  target_compile_definitions(ergolift_test_rtsan INTERFACE ERGOLIFT_RTSAN=1)
elseif(ERGOLIFT_RTSAN)
  find_file(ERGOLIFT_RTSAN_RUNTIME libclang_rt.rtsan-${CMAKE_SYSTEM_PROCESSOR}.a
            PATHS /usr/lib/llvm-22/lib/clang/22/lib/linux NO_DEFAULT_PATH)
  if(NOT ERGOLIFT_RTSAN_RUNTIME)
    message(FATAL_ERROR "RealtimeSanitizer's runtime libclang_rt.rtsan-${CMAKE_SYSTEM_PROCESSOR}.a not found "
                        "(Debian: libclang-rt-22-dev, installed by .ci/setup); -DERGOLIFT_RTSAN=OFF builds "
                        "the real-time tests without it")
  endif()
  target_link_options(ergolift_test_rtsan INTERFACE "LINKER:--whole-archive" ${ERGOLIFT_RTSAN_RUNTIME}
                      "LINKER:--no-whole-archive")
  target_link_libraries(ergolift_test_rtsan INTERFACE dl Threads::Threads rt)
  target_compile_definitions(ergolift_test_rtsan INTERFACE ERGOLIFT_RTSAN=1)
endif()
