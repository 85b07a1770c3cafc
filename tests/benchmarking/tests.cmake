# The shipped smoke benchmark end to end (label bench, < 60 s): kinonav bench on
# benchmarks/smoke.yaml, whole and as two merged shards, then the Planner Arena database is
# opened with python3's sqlite3 and its custom columns are checked.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET kinonav_cli)
  add_test(NAME bench_smoke
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/check_smoke_benchmark.py
            $<TARGET_FILE:kinonav_cli> ${PROJECT_SOURCE_DIR}/benchmarks/smoke.yaml
            ${PROJECT_BINARY_DIR}/test-tmp/bench_smoke
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(bench_smoke PROPERTIES LABELS bench TIMEOUT 120)
endif()

# Scale-out (label bench): tests/benchmarking/parallel_shards.yaml whole and as four shards run by
# GNU parallel, then merged; the two Planner Arena databases must be equal row for row apart from
# times. Fails when GNU parallel is missing (scripts/debian-packages.txt installs it).
if(Python3_Interpreter_FOUND AND TARGET kinonav_cli)
  add_test(NAME bench_parallel_shards
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/check_parallel_shards.py
            $<TARGET_FILE:kinonav_cli> ${CMAKE_CURRENT_LIST_DIR}/parallel_shards.yaml
            ${PROJECT_BINARY_DIR}/test-tmp/bench_parallel_shards 4
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(bench_parallel_shards PROPERTIES LABELS bench TIMEOUT 180)
endif()

# BenchmarkViewTest parses the viewer's JSON.
if(TARGET test_benchmarking)
  target_link_libraries(test_benchmarking PRIVATE nlohmann_json::nlohmann_json)
endif()
