# Oracles for the generated kernels: MuJoCo 2.2.2, Orocos KDL, finite differences, urdfdom.
add_executable(test_mjcf_builder test_mjcf_builder.cpp)
target_link_libraries(test_mjcf_builder PRIVATE ergolift_mjcf GTest::gtest_main)
gtest_discover_tests(test_mjcf_builder)

# Scenarios over the read-only reference models, with their folder substituted.
set(ORACLE_SCENARIO_DIR ${CMAKE_CURRENT_BINARY_DIR}/scenarios)
foreach(scenario reference arm)
  configure_file(scenarios/${scenario}.yaml.in ${ORACLE_SCENARIO_DIR}/${scenario}.yaml @ONLY)
  ergolift_generate(NAME ${scenario} SCENARIO ${ORACLE_SCENARIO_DIR}/${scenario}.yaml)
endforeach()

# test_oracle_<name>: mujoco_oracle_test.cpp on the robot, human and object of a scenario.
function(ergolift_add_oracle_test name scenario_file)
  set(ORACLE_NAME ${name})
  set(ORACLE_SCENARIO ${scenario_file})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  configure_file(oracle_scenario.hpp.in ${dir}/oracle_scenario.hpp @ONLY)
  add_executable(test_oracle_${name} mujoco_oracle_test.cpp)
  target_include_directories(test_oracle_${name} PRIVATE ${dir} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_oracle_${name} PRIVATE ergolift_gen_${name} ergolift_mjcf
    ergolift_rbd_checks ergolift_codegen_lib urdfdom::urdfdom_model GTest::gtest_main)
  target_compile_definitions(test_oracle_${name} PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
  gtest_discover_tests(test_oracle_${name} DISCOVERY_TIMEOUT 30)
endfunction()

ergolift_add_oracle_test(reference ${ORACLE_SCENARIO_DIR}/reference.yaml)

# test_kdl_<name>: kdl_oracle_test.cpp on the fixed-base chain of a scenario's robot.
find_package(orocos_kdl REQUIRED)
# KDL behind a plain-array interface, built for generic x86-64 like Debian's KDL so that
# Eigen's alignment agrees on both sides (see kdl_chain_reference.hpp).
add_library(ergolift_kdl_reference SHARED kdl_chain_reference.cpp)
target_include_directories(ergolift_kdl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(ergolift_kdl_reference PRIVATE ${orocos_kdl_LIBRARIES})
target_compile_options(ergolift_kdl_reference PRIVATE -march=x86-64 -mtune=generic)
set_target_properties(ergolift_kdl_reference PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
function(ergolift_add_kdl_test name scenario_file)
  set(ORACLE_NAME ${name})
  set(ORACLE_SCENARIO ${scenario_file})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  configure_file(oracle_arm.hpp.in ${dir}/oracle_arm.hpp @ONLY)
  add_executable(test_kdl_${name} kdl_oracle_test.cpp)
  target_include_directories(test_kdl_${name} PRIVATE ${dir} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_kdl_${name} PRIVATE ergolift_gen_${name} ergolift_rbd_checks
    ergolift_codegen_lib ergolift_kdl_reference GTest::gtest_main)
  target_compile_definitions(test_kdl_${name} PRIVATE ${ERGOLIFT_TEST_DEFINITIONS})
  gtest_discover_tests(test_kdl_${name} DISCOVERY_TIMEOUT 30)
endfunction()

ergolift_add_kdl_test(arm ${ORACLE_SCENARIO_DIR}/arm.yaml)
set(project_arm ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/project_arm.yaml)
ergolift_generate(NAME project_arm SCENARIO ${project_arm})
ergolift_add_kdl_test(project_arm ${project_arm})

# The project's own scenario (models/scenarios/paper.yaml), once its human model exists.
set(ERGOLIFT_PAPER_SCENARIO ${CMAKE_SOURCE_DIR}/models/scenarios/paper.yaml)
file(GLOB ergolift_human_urdfs ${CMAKE_SOURCE_DIR}/models/humans/*.urdf)
if(EXISTS ${ERGOLIFT_PAPER_SCENARIO} AND ergolift_human_urdfs)
  if(NOT TARGET ergolift_gen_paper)
    ergolift_generate(NAME paper SCENARIO ${ERGOLIFT_PAPER_SCENARIO})
  endif()
  ergolift_add_oracle_test(paper ${ERGOLIFT_PAPER_SCENARIO})
else()
  message(STATUS "oracle: paper scenario skipped (models/humans has no URDF yet)")
endif()
