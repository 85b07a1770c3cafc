# Google Benchmark micro-benchmarks: benchmarks/micro/*.cpp -> one target bench_micro.
find_package(benchmark REQUIRED)
file(GLOB micro_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp")
if(micro_sources)
  add_executable(bench_micro ${micro_sources})
  target_link_libraries(bench_micro PRIVATE kinonav::kinonav benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(bench_micro PRIVATE
    KINONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KINONAV_SHARED_MAPS_DIR="${KINONAV_SHARED_MAPS_DIR}")
  set_target_properties(bench_micro PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
endif()
