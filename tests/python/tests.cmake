# The Python module's tests (pytest, label "python"): run against the build tree's package
# (PYTHONPATH) and the built CLI, whose outputs they must equal. Excluded from the asan preset: an
# ASan-built extension does not load into a non-ASan interpreter.
if(TARGET kinonav_python)
  set(_kinonav_pytest_env
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;KINONAV_CLI=$<TARGET_FILE:kinonav_cli>;KINONAV_SOURCE_DIR=${PROJECT_SOURCE_DIR};KINONAV_PLUGIN_DIR=${PROJECT_BINARY_DIR}/plugins;KINONAV_PLUGIN_PATH=")
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${PROJECT_BINARY_DIR}/pytest-tmp
            ${PROJECT_SOURCE_DIR}/python/tests
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT "${_kinonav_pytest_env}")
endif()

# Install kinonav into a temporary prefix and use the installed Python package only (label "install").
if(TARGET kinonav_python)
  add_test(NAME install.python_package
    COMMAND ${CMAKE_COMMAND}
      -DKINONAV_BUILD_DIR=${PROJECT_BINARY_DIR}
      -DPYTHON=${Python3_EXECUTABLE}
      -DWORK_DIR=${PROJECT_BINARY_DIR}/install-test-python
      -DPYTHON_INSTALL_DIR=${KINONAV_PYTHON_INSTALL_DIR}
      -DCHECK_SCRIPT=${CMAKE_CURRENT_LIST_DIR}/check_installed_package.py
      -P ${CMAKE_CURRENT_LIST_DIR}/RunInstalledPackage.cmake)
  set_tests_properties(install.python_package PROPERTIES LABELS install TIMEOUT 600 RUN_SERIAL TRUE)
endif()
