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
# BenchmarkViewTest parses the viewer's JSON.
if(TARGET test_benchmarking)
  target_link_libraries(test_benchmarking PRIVATE nlohmann_json::nlohmann_json)
endif()
