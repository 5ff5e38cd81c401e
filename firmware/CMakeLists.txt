add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/platform/CMakeLists.txt)
  add_subdirectory(platform)
endif()
