# The viewer page (view.html) of real plans, runs and benchmarks in headless Chromium (label
# browser; in `make test`, not in the asan preset: they test the page, not C++ memory). Each test
# makes its data with the kinonav program and takes ~10-15 s. A missing chromium fails them.
find_program(KINONAV_PYTHON3 NAMES python3 REQUIRED)
foreach(kind plan plan-approximate run run-timeout bench)
  add_test(NAME browser_viewer_${kind}
           COMMAND ${KINONAV_PYTHON3} "${CMAKE_CURRENT_LIST_DIR}/viewer_test.py" ${kind}
                   --kinonav $<TARGET_FILE:kinonav_cli> --work "${PROJECT_BINARY_DIR}/test-tmp/browser/${kind}"
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  # Chromium is heavy: one browser test at a time beside the rest of the suite.
  set_tests_properties(browser_viewer_${kind} PROPERTIES LABELS browser TIMEOUT 300 RESOURCE_LOCK chromium)
endforeach()
