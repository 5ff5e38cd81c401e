# Makes the deploy bundle (cmake -P, from the `bundle` target of firmware/rt/CMakeLists.txt):
# a folder ergolift-rt-<scenario>-<processor>/ with the program, its parameters and
# references, the self-test trace, the service unit and the bring-up README, archived as
# <folder>.tar.gz beside it. Inputs: RT (the program), SCENARIO, PROCESSOR, DEPLOY (this
# folder), TRACE (the trace folder), OUT (where to write), EMULATOR (may be empty).
foreach(v RT SCENARIO PROCESSOR DEPLOY TRACE OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "make_bundle.cmake: ${v} not set")
  endif()
endforeach()
set(name ergolift-rt-${SCENARIO}-${PROCESSOR})
set(root ${OUT}/${name})
file(REMOVE_RECURSE ${root} ${root}.tar.gz)
file(MAKE_DIRECTORY ${root}/bin ${root}/share ${root}/selftest)
file(COPY ${RT} DESTINATION ${root}/bin)
file(COPY ${DEPLOY}/ergolift-rt.service ${DEPLOY}/README.md DESTINATION ${root})
file(COPY ${TRACE} DESTINATION ${root}/selftest)
file(COPY ${TRACE}/references.yaml DESTINATION ${root}/share)
# EMULATOR: how to run a program of a cross build here (CMAKE_CROSSCOMPILING_EMULATOR).
execute_process(COMMAND ${EMULATOR} ${RT} parameters OUTPUT_FILE ${root}/share/parameters.yaml RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "make_bundle.cmake: ${RT} parameters failed (${status})")
endif()
file(WRITE ${root}/BUNDLE "scenario ${SCENARIO}\nprocessor ${PROCESSOR}\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E tar czf ${name}.tar.gz ${name} WORKING_DIRECTORY ${OUT}
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "make_bundle.cmake: the archive failed (${status})")
endif()
message(STATUS "bundle: ${root}.tar.gz")
