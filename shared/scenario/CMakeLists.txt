# The scenario's one home: its readers (scenario, parameters and references files) and the
# atomic file write every tool uses. Headers: shared/include/ergolift/scenario/.
add_library(ergolift_scenario STATIC
  src/scenario_reader.cpp
  src/parameters.cpp
  src/references.cpp
  src/references_writer.cpp
  src/atomic_file.cpp)
target_link_libraries(ergolift_scenario PUBLIC ergolift_shared PRIVATE yaml-cpp)
