# Perception and stream benchmarks (programs, not tests; --json for machine-readable output):
#   bench_ik           one dynamical-IK update, 29-DoF human with its 16 sensors (and the
#                      reference humanSubject03 with 18)
#   bench_dds_latency  publisher (ergolift-stream, another process) to the robot-side hand-off
#                      on loopback, beside ddsperf ping-pong on the same machine
# The robot-side reader (added here if firmware/platform has not added it).
if(NOT TARGET ergolift_platform_dds)
  add_subdirectory(${PROJECT_SOURCE_DIR}/firmware/platform/dds ${PROJECT_BINARY_DIR}/firmware/platform/dds)
endif()

add_executable(bench_ik bench_ik.cpp)
target_link_libraries(bench_ik PRIVATE ergolift_perception ergolift_gen_paper
  ergolift_gen_perception_reference benchmark::benchmark)

add_executable(bench_dds_latency bench_dds_latency.cpp)
target_link_libraries(bench_dds_latency PRIVATE ergolift_platform_dds)
target_compile_definitions(bench_dds_latency PRIVATE ERGOLIFT_STREAM_EXE="$<TARGET_FILE:ergolift-stream>")
add_dependencies(bench_dds_latency ergolift-stream)
