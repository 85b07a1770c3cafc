# cmake -P script: install the build tree into WORK_DIR/prefix and use the installed Python package
# only (its site-packages on PYTHONPATH, run outside the source and build trees): import, bundled
# data, a plugin by bare name from the installed plugin directory, one plan.
foreach(var KINONAV_BUILD_DIR PYTHON WORK_DIR PYTHON_INSTALL_DIR CHECK_SCRIPT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "RunInstalledPackage.cmake: -D${var}=... missing")
  endif()
endforeach()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${KINONAV_BUILD_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${err}")
endif()
if(NOT EXISTS "${prefix}/${PYTHON_INSTALL_DIR}/kinonav/__init__.py")
  message(FATAL_ERROR "not installed: ${prefix}/${PYTHON_INSTALL_DIR}/kinonav/__init__.py")
endif()
# The check script is copied out of the source tree so that nothing but the prefix is importable.
file(COPY "${CHECK_SCRIPT}" DESTINATION "${WORK_DIR}")
get_filename_component(script "${CHECK_SCRIPT}" NAME)
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=KINONAV_PLUGIN_PATH "PYTHONPATH=${prefix}/${PYTHON_INSTALL_DIR}"
          "${PYTHON}" -s "${WORK_DIR}/${script}" "${prefix}"
  WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed package check failed (${rc}):\n${out}\n${err}")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
