# The human-state stream: estimate the person's state and publish it over Cyclone DDS.
#   ergolift_stream   library: HumanStatePublisher, run_stream() (the `ergolift stream` subcommand)
#   ergolift-stream   the subcommand as its own program
# The DDS types come from shared/msg (target ergolift_msg_dds).

add_library(ergolift_stream STATIC
  src/human_state_publisher.cpp
  src/run_stream.cpp)
target_include_directories(ergolift_stream PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_stream PUBLIC ergolift_msg_dds ergolift_perception ergolift_gen_paper)

add_executable(ergolift-stream src/main.cpp)
target_link_libraries(ergolift-stream PRIVATE ergolift_stream)
