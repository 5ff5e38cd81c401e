# The build machine's half of the bare-metal image's test (firmware/baremetal): writes the
# scene the image compiles in and compares the image's torques with the same cycles run
# here. .ci/cross-arm-none-eabi runs both around the image under qemu-system-arm.
add_executable(ergolift-baremetal-scene baremetal_scene.cpp)
target_include_directories(ergolift-baremetal-scene PRIVATE ${PROJECT_SOURCE_DIR}/firmware/baremetal/include)
target_link_libraries(ergolift-baremetal-scene PRIVATE ergolift_controller_paper ergolift_config)

# Without the cross compiler too: the scene's lists carry every field the controller reads
# (the writer refuses a scene whose copy read back from them ticks otherwise).
add_test(NAME baremetal.scene_lists_are_complete
  COMMAND ergolift-baremetal-scene header ${CMAKE_CURRENT_BINARY_DIR}/scene.hpp)
add_test(NAME baremetal.scene_writer_answers_help COMMAND ergolift-baremetal-scene --help)
set_tests_properties(baremetal.scene_writer_answers_help PROPERTIES
                     PASS_REGULAR_EXPRESSION "^usage: ergolift-baremetal-scene header FILE")
