# Code both sides use. ergolift_shared is header-only (spatial algebra, the runtime contract,
# the scenario's defaults, messages, hand-offs): nothing here allocates in anything the tick
# calls. ergolift_scenario (scenario/) holds the readers of the scenario's files.
add_library(ergolift_shared INTERFACE)
target_include_directories(ergolift_shared INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:include>)
set_target_properties(ergolift_shared PROPERTIES EXPORT_NAME shared)
install(TARGETS ergolift_shared EXPORT ergoliftTargets)
install(DIRECTORY include/ DESTINATION include)
target_link_libraries(ergolift_shared INTERFACE Eigen3::Eigen)

add_subdirectory(heap_counter)
add_subdirectory(scenario)
add_subdirectory(msg)
