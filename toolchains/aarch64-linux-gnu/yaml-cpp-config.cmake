# yaml-cpp for the aarch64 cross build (toolchains/aarch64-linux-gnu.cmake says why): the
# target yaml-cpp, as Debian's own package file names it, on the arm64 runtime library and the
# architecture-independent headers of the build machine's libyaml-cpp-dev, in /usr/include,
# which the cross compiler searches after its own folders (named here, it would come first).
set(yaml-cpp_VERSION 0.7.0)
find_library(YAML_CPP_ARM64_LIBRARY NAMES libyaml-cpp.so.0.7 PATHS /usr/lib/aarch64-linux-gnu
             NO_DEFAULT_PATH)
find_path(YAML_CPP_INCLUDE_DIR yaml-cpp/yaml.h PATHS /usr/include NO_DEFAULT_PATH)
if(NOT YAML_CPP_ARM64_LIBRARY OR NOT YAML_CPP_INCLUDE_DIR)
  set(yaml-cpp_FOUND FALSE)
  set(yaml-cpp_NOT_FOUND_MESSAGE
      "needs libyaml-cpp0.7:arm64 and libyaml-cpp-dev (the headers); bash .ci/setup installs both")
  return()
endif()
if(NOT TARGET yaml-cpp)
  add_library(yaml-cpp SHARED IMPORTED)
  set_target_properties(yaml-cpp PROPERTIES IMPORTED_LOCATION ${YAML_CPP_ARM64_LIBRARY})
endif()
set(YAML_CPP_LIBRARIES yaml-cpp)
