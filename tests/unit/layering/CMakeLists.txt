# The layering, checked on the sources and on the built robot program:
# - nothing under firmware/ includes a header of codegen/, and codegen/ includes nothing of
#   firmware/ (its include path holds only shared/ and its own headers, so the build checks
#   the second: these greps check the text);
# - ergolift-rt links no urdfdom and holds no path of the source tree;
# - ergolift-rt runs from / (it needs no file of the source tree).
add_test(NAME layering.firmware_includes_no_codegen_header
  COMMAND sh -c "! grep -rnE '^#include .ergolift/codegen/' '${CMAKE_SOURCE_DIR}/firmware'")
add_test(NAME layering.codegen_includes_no_firmware_header
  COMMAND sh -c "! grep -rnE '^#include .ergolift/(rbd|control|qp|can|platform|config|rt)/' '${CMAKE_SOURCE_DIR}/codegen/src' '${CMAKE_SOURCE_DIR}/codegen/include'")
add_test(NAME layering.robot_program_links_no_urdf_parser
  COMMAND sh -c "ldd '$<TARGET_FILE:ergolift-rt>' > /dev/null && ! ldd '$<TARGET_FILE:ergolift-rt>' | grep -iE 'urdf|console_bridge|tinyxml'")
add_test(NAME layering.robot_program_holds_no_source_path
  COMMAND sh -c "! grep -c -F '${CMAKE_SOURCE_DIR}' '$<TARGET_FILE:ergolift-rt>'")
add_test(NAME layering.robot_program_runs_from_the_root
  COMMAND $<TARGET_FILE:ergolift-rt> bench --ticks 50
  WORKING_DIRECTORY /)
