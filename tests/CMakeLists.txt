find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Where tests find the project's models and the read-only reference models.
set(ERGOLIFT_TEST_DEFINITIONS
    ERGOLIFT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ERGOLIFT_REFERENCE_DIR="${ERGOLIFT_REFERENCE_DIR}")

if(ERGOLIFT_TEST_SET STREQUAL "sanitize")
  # The sanitizer build (.ci/sanitize): the unit tests of the readers, the QP, the drives'
  # master, the safety layer, perception and the hand-offs, and the hardware-in-loop replays,
  # not the long simulations, the oracles or the wall-clock tests (their time under the
  # sanitizers would measure the sanitizers). Built by the target ergolift_tests.
  set(sanitized support unit/can unit/codegen unit/heap_counter unit/models unit/perception unit/qp
      unit/realtime unit/safety unit/scenario unit/stream hil fuzz)
  set(targets "")
  foreach(dir IN LISTS sanitized)
    add_subdirectory(${dir})
    get_property(dir_targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    list(APPEND targets ${dir_targets})
  endforeach()
  add_custom_target(ergolift_tests DEPENDS ${targets} ergolift-qp ergolift-rt)
else()
  ergolift_add_subdirectories()
endif()
