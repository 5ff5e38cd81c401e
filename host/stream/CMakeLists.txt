# The human-state stream: estimate the person's state and publish it over Cyclone DDS.
#   ergolift_suit_dds  library: the suit's and the shoes' raw samples as ROS 2 messages
#                      (SuitPublisher, SuitSubscriber, SuitFrameAssembler); the simulator
#                      links it to publish its simulated person's suit
#   ergolift_stream    library: HumanStatePublisher, run_stream() (the `ergolift stream` subcommand)
#   ergolift-stream    the subcommand as its own program
# The DDS types come from shared/msg (target ergolift_msg_dds).

add_library(ergolift_suit_dds STATIC
  src/suit_frame_assembler.cpp
  src/suit_publisher.cpp
  src/suit_subscriber.cpp)
target_include_directories(ergolift_suit_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_suit_dds PUBLIC ergolift_msg_dds ergolift_perception)

add_library(ergolift_stream STATIC
  src/human_state_publisher.cpp
  src/run_stream.cpp)
target_include_directories(ergolift_stream PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ergolift_stream PUBLIC ergolift_msg_dds ergolift_perception ergolift_gen_paper
  ergolift_suit_dds)

add_executable(ergolift-stream src/main.cpp)
target_link_libraries(ergolift-stream PRIVATE ergolift_stream)
