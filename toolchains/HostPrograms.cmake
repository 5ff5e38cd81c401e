# Cross builds run the build machine's programs at build time, never the target's: they come
# from a native build's bin/ (ERGOLIFT_HOST_BIN, default <checkout>/build/bin).
# ergolift_require_host_programs(NAME...) stops the configuration, naming the first program
# missing there and how to build it.
function(ergolift_require_host_programs)
  foreach(name IN LISTS ARGN)
    if(NOT EXISTS ${ERGOLIFT_HOST_BIN}/${name})
      list(JOIN ARGN " " targets)
      message(FATAL_ERROR "${ERGOLIFT_HOST_BIN}/${name} not found: build the build machine's first "
                          "(cmake --build build --target ${targets}) or set ERGOLIFT_HOST_BIN")
    endif()
  endforeach()
endfunction()
