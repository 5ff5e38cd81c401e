find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Where tests find the project's models and the read-only reference models.
set(ERGOLIFT_TEST_DEFINITIONS
    ERGOLIFT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ERGOLIFT_REFERENCE_DIR="${ERGOLIFT_REFERENCE_DIR}")

# A test that starts one of the project's programs through the shell names it with this
# prefix: in a cross build the program runs under the emulator too (qemu-user follows no exec).
set(ERGOLIFT_TEST_LAUNCHER "")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " ERGOLIFT_TEST_LAUNCHER)
  string(APPEND ERGOLIFT_TEST_LAUNCHER " ")
endif()

if(ERGOLIFT_TEST_SET STREQUAL "firmware")
  # The cross builds' tests (ERGOLIFT_FIRMWARE_ONLY, toolchains/): those of the sanitizer's set
  # that test the robot computer's side, on the target's processor under the emulator. The
  # simulated drives and the QP files are what the drives' master and the solver are tested
  # against. Not unit/control nor unit/estimation (which uses unit/control's iCub 3 kernels):
  # their second generated controller and their tests are the most expensive compiles of the
  # tree, and the HIL replays already compare every command of the paper controller's ticks
  # on the robot's own estimates.
  add_subdirectory(${PROJECT_SOURCE_DIR}/host/sim/drives ${PROJECT_BINARY_DIR}/host/sim/drives)
  add_subdirectory(${PROJECT_SOURCE_DIR}/host/qp ${PROJECT_BINARY_DIR}/host/qp)
  set(firmware_tests support unit/can unit/heap_counter unit/qp unit/realtime unit/safety
      unit/scenario hil)
  foreach(dir IN LISTS firmware_tests)
    add_subdirectory(${dir})
  endforeach()
elseif(ERGOLIFT_TEST_SET STREQUAL "sanitize")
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
