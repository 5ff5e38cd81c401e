# ergolift_generate(NAME <name> SCENARIO <file> [AGENTS robot human object] [CONTROLLER])
#
# Runs ergolift-codegen on a scenario at build time and defines the INTERFACE target
# ergolift_gen_<name>, whose include folder holds
#   ergolift/gen/<name>/<agent>/model.hpp   the constexpr model, for agent in robot, human,
#                                           object (the algorithms: ergolift/rbd/*.hpp)
#   ergolift/gen/<name>/scenario.hpp        the coupled system: contacts, QP sizes
#   ergolift/gen/<name>/parameters.hpp      the scenario's parameters
# With CONTROLLER, also ergolift/gen/<name>/controller.hpp and the STATIC library
# ergolift_controller_<name>, which compiles the collaborative controller once for the
# scenario; include controller.hpp and link that library instead of instantiating it.
# The generator writes a depfile naming the scenario and every URDF it read, so editing
# any of them regenerates; it rewrites only files whose content changed.
#
# The same function in this tree and in the installed package (find_package(ergolift)):
# ERGOLIFT_CODEGEN and ERGOLIFT_CORE name the generator and the kernels' header library
# (here ergolift-codegen and ergolift_core; in the package ergolift::codegen, ergolift::core).
set(ERGOLIFT_GENERATED_AGENTS robot human object)
if(NOT DEFINED ERGOLIFT_CODEGEN)
  set(ERGOLIFT_CODEGEN ergolift-codegen)
  set(ERGOLIFT_CORE ergolift_core)
endif()

function(ergolift_generate)
  cmake_parse_arguments(GEN "CONTROLLER" "NAME;SCENARIO" "AGENTS" ${ARGN})
  if(NOT GEN_AGENTS)
    set(GEN_AGENTS ${ERGOLIFT_GENERATED_AGENTS})
  endif()
  set(root ${CMAKE_BINARY_DIR}/generated/${GEN_NAME})
  set(out ${root}/ergolift/gen/${GEN_NAME})
  set(outputs ${out}/scenario.hpp ${out}/parameters.hpp)
  foreach(agent IN LISTS GEN_AGENTS)
    list(APPEND outputs ${out}/${agent}/model.hpp)
  endforeach()
  set(controller_flag "")
  if(GEN_CONTROLLER)
    set(controller_flag --controller)
    list(APPEND outputs ${out}/controller.hpp ${out}/controller.cpp)
  endif()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${ERGOLIFT_CODEGEN} ${GEN_SCENARIO} -o ${root} --name ${GEN_NAME} ${controller_flag}
            --depfile ${root}/${GEN_NAME}.d
    DEPENDS ${ERGOLIFT_CODEGEN} ${GEN_SCENARIO}
    DEPFILE ${root}/${GEN_NAME}.d
    COMMENT "Generating kernels for scenario ${GEN_NAME}"
    VERBATIM)
  add_custom_target(ergolift_gen_${GEN_NAME}_files DEPENDS ${outputs})
  add_library(ergolift_gen_${GEN_NAME} INTERFACE)
  add_dependencies(ergolift_gen_${GEN_NAME} ergolift_gen_${GEN_NAME}_files)
  target_include_directories(ergolift_gen_${GEN_NAME} INTERFACE ${root})
  target_link_libraries(ergolift_gen_${GEN_NAME} INTERFACE ${ERGOLIFT_CORE})
  if(GEN_CONTROLLER)
    add_library(ergolift_controller_${GEN_NAME} STATIC ${out}/controller.cpp)
    target_link_libraries(ergolift_controller_${GEN_NAME} PUBLIC ergolift_gen_${GEN_NAME})
  endif()
endfunction()
