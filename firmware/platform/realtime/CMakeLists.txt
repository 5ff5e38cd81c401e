# The robot computer's own clock: a periodic wake-up on CLOCK_MONOTONIC with its overruns
# and wake-up latency counted, and the real-time setup of the process (memory locked,
# SCHED_FIFO, CPU affinity) with a warning or an error for what it cannot get.
add_library(ergolift_platform_realtime STATIC src/periodic_clock.cpp src/realtime_setup.cpp)
target_include_directories(ergolift_platform_realtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
