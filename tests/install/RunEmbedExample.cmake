# cmake -P script: install the build tree into WORK_DIR/prefix, build examples/embed against the
# installed package only, and run it with the built-in planner and with an installed plugin.
foreach(var KINONAV_BUILD_DIR EXAMPLE_SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "RunEmbedExample.cmake: -D${var}=... missing")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(ENV{KINONAV_PLUGIN_PATH} "")  # plugins come from the installed plugin directory only
file(REMOVE_RECURSE "${WORK_DIR}")
run(${CMAKE_COMMAND} --install "${KINONAV_BUILD_DIR}" --prefix "${prefix}")
foreach(f include/kinonav/kinonav.h include/kinonav/planning/PluginApi.h lib/cmake/kinonav/kinonavConfig.cmake
          lib/kinonav/plugins/kinonav_grid_astar.so lib/kinonav/plugins/kinonav_kinodynamic_astar.so
          share/kinonav/robots/point.yaml bin/kinonav)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()

# Only the installed package is visible: no package registry, no source or build tree paths.
set(launcher "")
if(COMPILER_LAUNCHER)
  set(launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER}")
endif()
run(${CMAKE_COMMAND} -S "${EXAMPLE_SOURCE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")

function(expect_output text)
  string(FIND "${last_output}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "embed_example printed no '${text}':\n${last_output}")
  endif()
endfunction()
run("${WORK_DIR}/build/embed_example")
message(STATUS "${last_output}")
expect_output("planner kinodynamic_astar from built-in")
expect_output("solved: ")
run("${WORK_DIR}/build/embed_example" kinodynamic_astar)
message(STATUS "${last_output}")
expect_output("planner kinodynamic_astar from ${prefix}/lib/kinonav/plugins/kinonav_kinodynamic_astar.so")
expect_output("solved: ")
file(REMOVE_RECURSE "${WORK_DIR}")
