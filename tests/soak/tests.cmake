# Soak over random worlds (benchmarks/soak.py, issue 18 item 2): closed-loop runs in virtual time on
# maps from `kinonav make-map`, with unknown boxes and blind walkers; the script exits 1 unless
# every run is collision-free and >= 98 % arrive.
#   soak_quick  3 small worlds (10-12 m), about 11 CPU seconds; in `make test`.
#   soak_sweep  the recorded 200-world sweep of benchmarks/results/soak.md (label long, about
#               0.25 CPU hours; it runs 3 jobs, so start it niced on a shared machine).
# Both need Debian's python3 with numpy, scipy and PyYAML; the label 'python' keeps them out of the
# asan preset (the runs are the plain kinonav executable, nothing there is instrumented).
if(NOT TARGET kinonav_cli OR NOT Python3_EXECUTABLE)
  return()
endif()
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy, scipy.ndimage, yaml"
                RESULT_VARIABLE _soak_python_result OUTPUT_QUIET ERROR_QUIET)
if(NOT _soak_python_result EQUAL 0)
  message(STATUS "soak: ${Python3_EXECUTABLE} lacks numpy, scipy or PyYAML (Debian: python3-numpy python3-scipy "
                 "python3-yaml): soak_quick and soak_sweep are skipped")
  return()
endif()
set(_soak "${PROJECT_SOURCE_DIR}/benchmarks/soak.py")
add_test(NAME soak_quick
         COMMAND "${Python3_EXECUTABLE}" "${_soak}" --build "${PROJECT_BINARY_DIR}" --out "${PROJECT_BINARY_DIR}/soak-quick"
                 --seeds 1 2 3 --size-min 10 --size-max 12 --check)
set_tests_properties(soak_quick PROPERTIES LABELS "navigation;python" TIMEOUT 300)
add_test(NAME soak_sweep
         COMMAND "${Python3_EXECUTABLE}" "${_soak}" --build "${PROJECT_BINARY_DIR}" --out "${PROJECT_BINARY_DIR}/soak"
                 --runs 200 --first-seed 1 --jobs 3 --check)
set_tests_properties(soak_sweep PROPERTIES LABELS "navigation;python;long" TIMEOUT 0 RUN_SERIAL TRUE)
