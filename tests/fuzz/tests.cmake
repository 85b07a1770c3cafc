# libFuzzer target for the DeepRobotics packet parsers (src/bridge/DeepRoboticsProtocol.cpp).
#
# libFuzzer exists only in clang, and the rest of the project is usually built with gcc. So the
# fuzz binary is not a normal target of the main compiler: a custom command compiles the
# parser's own sources (they need nothing but the C++ standard library) with clang++ and
# -fsanitize=fuzzer,address,undefined, whatever CMAKE_CXX_COMPILER is. That keeps the
# sanitizer flags out of every other target and needs no ExternalProject. Without a clang++
# whose libFuzzer runtime links (Debian: clang + libclang-rt-14-dev), the target and its test
# are skipped with a message.

# KINONAV_BUILD_FUZZERS=OFF (preset asan) leaves all fuzz targets out: the sanitizer suite
# builds only libraries, the CLI, plugins and test executables.
option(KINONAV_BUILD_FUZZERS "Build the libFuzzer targets and their 'fuzz' tests (needs clang++)" ON)
if(NOT KINONAV_BUILD_FUZZERS)
  message(STATUS "fuzz: KINONAV_BUILD_FUZZERS is OFF: fuzz targets and tests are skipped")
  return()
endif()

# A fixed seed keeps the CTest runs reproducible (a CI failure can be replayed with the same
# seed); 0 lets libFuzzer pick one, for exploratory runs: -DKINONAV_FUZZ_SEED=0.
set(KINONAV_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed for the fuzz tests (0 = random)")

# Two CTest entries per target. <name> (label 'fuzz', in the default suite) runs a fixed number of
# executions with the fixed seed, so every machine does exactly the same work and a pass or a
# failure does not depend on the machine's speed or load. <name>_long (labels 'fuzz;long', not in
# `make test`) runs for KINONAV_FUZZ_LONG_SECONDS of wall time, to find new inputs; <name>_million
# (labels 'fuzz;long') runs KINONAV_FUZZ_MILLION_RUNS executions.
set(KINONAV_FUZZ_RUNS 10000 CACHE STRING "Executions of each file-parser fuzz test in the default suite")
set(KINONAV_FUZZ_RUNS_PACKETS 200000 CACHE STRING "Executions of the packet-parser fuzz test in the default suite")
set(KINONAV_FUZZ_LONG_SECONDS 600 CACHE STRING "Seconds each 'long' fuzz test runs")
# <name>_million (labels 'fuzz;long'): the recorded long run of docs/reliability.md, a fixed number
# of executions (10^6) with the fixed seed; it grows the build tree's corpus, which
# tests/fuzz/merge_corpus.sh minimises into the committed one.
set(KINONAV_FUZZ_MILLION_RUNS 1000000 CACHE STRING "Executions of each '<target>_million' fuzz test")
# Per-input timeout of the long runs (libFuzzer -timeout, wall clock; the last one given wins): an
# input runs in milliseconds, but a run of hours at low priority on a shared machine is sometimes
# starved for more than the default suite's 10 s, which is not a slow input.
set(KINONAV_FUZZ_LONG_UNIT_TIMEOUT 120 CACHE STRING "Seconds one input may take in the 'long' fuzz tests")
function(kinonav_add_fuzz_runs name bin dirs_fixture runs)
  set(env "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  add_test(NAME ${name} COMMAND "${bin}" -seed=${KINONAV_FUZZ_SEED} -runs=${runs} -print_final_stats=1 ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 900 FIXTURES_REQUIRED ${dirs_fixture} ENVIRONMENT "${env}")
  add_test(NAME ${name}_long
           COMMAND "${bin}" -seed=${KINONAV_FUZZ_SEED} -max_total_time=${KINONAV_FUZZ_LONG_SECONDS} -print_final_stats=1 ${ARGN}
                   -timeout=${KINONAV_FUZZ_LONG_UNIT_TIMEOUT})
  set_tests_properties(${name}_long PROPERTIES LABELS "fuzz;long" TIMEOUT 0 FIXTURES_REQUIRED ${dirs_fixture}
                       ENVIRONMENT "${env}")
  add_test(NAME ${name}_million
           COMMAND "${bin}" -seed=${KINONAV_FUZZ_SEED} -runs=${KINONAV_FUZZ_MILLION_RUNS} -print_final_stats=1 ${ARGN}
                   -timeout=${KINONAV_FUZZ_LONG_UNIT_TIMEOUT})
  set_tests_properties(${name}_million PROPERTIES LABELS "fuzz;long" TIMEOUT 0 FIXTURES_REQUIRED ${dirs_fixture}
                       ENVIRONMENT "${env}")
endfunction()

set(_fuzz_name fuzz_packet_parser)
set(_fuzz_sources
  "${PROJECT_SOURCE_DIR}/tests/fuzz/PacketParserFuzz.cpp"
  "${PROJECT_SOURCE_DIR}/src/bridge/DeepRoboticsProtocol.cpp")
set(_fuzz_headers
  "${PROJECT_SOURCE_DIR}/include/kinonav/bridge/DeepRoboticsProtocol.h"
  "${PROJECT_SOURCE_DIR}/include/kinonav/bridge/LittleEndian.h"
  "${PROJECT_SOURCE_DIR}/include/kinonav/robot/Odometry.h")

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(KINONAV_FUZZ_CXX "${CMAKE_CXX_COMPILER}" CACHE FILEPATH "clang++ used for libFuzzer targets")
else()
  find_program(KINONAV_FUZZ_CXX NAMES clang++ clang++-16 clang++-15 clang++-14 DOC "clang++ used for libFuzzer targets")
endif()

if(KINONAV_FUZZ_CXX AND NOT DEFINED KINONAV_FUZZ_WORKS)
  # Does this clang link a libFuzzer binary with ASan and UBSan? (clang without the runtime
  # package compiles but fails to link.)
  set(_probe_dir "${PROJECT_BINARY_DIR}/fuzz-probe")
  file(MAKE_DIRECTORY "${_probe_dir}")
  file(WRITE "${_probe_dir}/probe.cpp"
    "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(
    COMMAND "${KINONAV_FUZZ_CXX}" -fsanitize=fuzzer,address,undefined "${_probe_dir}/probe.cpp" -o "${_probe_dir}/probe"
    RESULT_VARIABLE _probe_result OUTPUT_QUIET ERROR_QUIET)
  if(_probe_result EQUAL 0)
    set(KINONAV_FUZZ_WORKS ON CACHE INTERNAL "clang++ links -fsanitize=fuzzer")
  else()
    set(KINONAV_FUZZ_WORKS OFF CACHE INTERNAL "clang++ links -fsanitize=fuzzer")
  endif()
endif()

if(NOT KINONAV_FUZZ_CXX OR NOT KINONAV_FUZZ_WORKS)
  message(STATUS "fuzz: no clang++ with a working libFuzzer runtime (Debian: clang, libclang-rt-14-dev): "
                 "${_fuzz_name} and its 'fuzz' test are skipped")
  return()
endif()
message(STATUS "fuzz: ${_fuzz_name} built with ${KINONAV_FUZZ_CXX}")

set(_fuzz_bin "${PROJECT_BINARY_DIR}/${_fuzz_name}")
add_custom_command(
  OUTPUT "${_fuzz_bin}"
  COMMAND "${KINONAV_FUZZ_CXX}" -std=c++17 -g -O1 -fno-omit-frame-pointer
          -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
          -I "${PROJECT_SOURCE_DIR}/include" ${_fuzz_sources} -o "${_fuzz_bin}"
  DEPENDS ${_fuzz_sources} ${_fuzz_headers}
  COMMENT "Building ${_fuzz_name} with clang++ (libFuzzer + ASan + UBSan)"
  VERBATIM)
add_custom_target(${_fuzz_name} ALL DEPENDS "${_fuzz_bin}")

# New inputs go to a corpus directory in the build tree (the first directory libFuzzer is given);
# the committed seeds are read only. Crash reproducers land in fuzz/artifacts/.
set(_fuzz_work "${PROJECT_BINARY_DIR}/fuzz")
add_test(NAME ${_fuzz_name}_dirs
         COMMAND "${CMAKE_COMMAND}" -E make_directory "${_fuzz_work}/corpus-packets" "${_fuzz_work}/artifacts")
set_tests_properties(${_fuzz_name}_dirs PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_packet_dirs)
kinonav_add_fuzz_runs(${_fuzz_name} "${_fuzz_bin}" fuzz_packet_dirs ${KINONAV_FUZZ_RUNS_PACKETS}
  "-dict=${PROJECT_SOURCE_DIR}/tests/fuzz/packets.dict"
  "-artifact_prefix=${_fuzz_work}/artifacts/"
  "${_fuzz_work}/corpus-packets" "${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/packets")

# ---- File-parser fuzz targets -------------------------------------------------------------
# Same mechanism as above: each target compiles the parser's own sources with clang++ and the
# fuzzer + ASan + UBSan runtime, linked against the system yaml-cpp / libpng. Property checked by
# every harness (tests/fuzz/FuzzSupport.h): the parser returns a valid object (invariants checked)
# or throws kinonav::InputError; any other exception aborts. One CTest entry per target, label
# 'fuzz', a fixed number of executions (kinonav_add_fuzz_runs); a crash, a leak or a broken
# property fails the test.
find_path(KINONAV_FUZZ_EIGEN_DIR Eigen/Core PATH_SUFFIXES eigen3 DOC "Eigen headers for the fuzz targets")

set(_src "${PROJECT_SOURCE_DIR}/src")
set(_common_sources "${_src}/common/InputError.cpp" "${_src}/common/YamlFields.cpp" "${_src}/common/AtomicFile.cpp"
                    "${_src}/common/NumberText.cpp" "${_src}/common/InputLimits.cpp")
set(_raster_sources "${_src}/map/PgmImage.cpp" "${_src}/map/PngImage.cpp" "${_src}/map/RasterImage.cpp")
set(_map_sources ${_raster_sources} "${_src}/map/RosMapLoader.cpp" "${_src}/map/MovingAiLoader.cpp"
                 "${_src}/map/OccupancyGrid.cpp" "${_src}/map/GridGeometry.cpp" "${_src}/map/MapIO.cpp")
file(GLOB _navigation_scenario_sources CONFIGURE_DEPENDS
     "${_src}/navigation/Scenario.cpp" "${_src}/navigation/Shape.cpp" "${_src}/navigation/MovingObstacle.cpp"
     "${_src}/navigation/SimWorld.cpp" "${_src}/map/Costmap.cpp" "${_src}/map/DistanceField.cpp"
     "${_src}/map/GridChange.cpp"
     "${_src}/robot/RobotModel.cpp" "${_src}/robot/VelocityLimits.cpp" "${_src}/optimization/TebConfig.cpp"
     "${_src}/planning/HardConstraint.cpp")
file(GLOB_RECURSE _fuzz_all_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/kinonav/*.h"
     "${_src}/map/*.h" "${PROJECT_SOURCE_DIR}/tests/fuzz/*.h")

# kinonav_add_parser_fuzzer(<name> <corpus dir name> <harness.cpp> SOURCES ... LIBS ...)
function(kinonav_add_parser_fuzzer name corpus harness)
  cmake_parse_arguments(PARSE_ARGV 3 F "" "" "SOURCES;LIBS")
  set(bin "${PROJECT_BINARY_DIR}/${name}")
  set(sources "${PROJECT_SOURCE_DIR}/tests/fuzz/${harness}" ${F_SOURCES})
  add_custom_command(
    OUTPUT "${bin}"
    COMMAND "${KINONAV_FUZZ_CXX}" -std=c++17 -g -O1 -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I "${PROJECT_SOURCE_DIR}/include" -isystem "${KINONAV_FUZZ_EIGEN_DIR}"
            ${sources} ${F_LIBS} -o "${bin}"
    DEPENDS ${sources} ${_fuzz_all_headers}
    COMMENT "Building ${name} with clang++ (libFuzzer + ASan + UBSan)"
    VERBATIM)
  add_custom_target(${name} ALL DEPENDS "${bin}")
  set(work "${PROJECT_BINARY_DIR}/fuzz")
  add_test(NAME ${name}_dirs COMMAND "${CMAKE_COMMAND}" -E make_directory "${work}/corpus-${corpus}" "${work}/artifacts")
  set_tests_properties(${name}_dirs PROPERTIES LABELS fuzz FIXTURES_SETUP ${name}_dirs)
  set(dict "${PROJECT_SOURCE_DIR}/tests/fuzz/${corpus}.dict")
  set(dict_arg "")
  if(EXISTS "${dict}")
    set(dict_arg "-dict=${dict}")
  endif()
  kinonav_add_fuzz_runs(${name} "${bin}" ${name}_dirs ${KINONAV_FUZZ_RUNS}
    -rss_limit_mb=1536 -timeout=10 -max_len=65536 ${dict_arg}
    "-artifact_prefix=${work}/artifacts/${name}-"
    "${work}/corpus-${corpus}" "${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${corpus}")
endfunction()

if(NOT KINONAV_FUZZ_EIGEN_DIR)
  message(STATUS "fuzz: Eigen headers not found: the file-parser fuzz targets are skipped")
  return()
endif()
kinonav_add_parser_fuzzer(fuzz_pgm_reader pgm PgmReaderFuzz.cpp SOURCES ${_common_sources} ${_raster_sources} LIBS -lyaml-cpp -lpng)
kinonav_add_parser_fuzzer(fuzz_png_reader png PngReaderFuzz.cpp SOURCES ${_common_sources} ${_raster_sources} LIBS -lyaml-cpp -lpng)
kinonav_add_parser_fuzzer(fuzz_ros_map ros_map RosMapFuzz.cpp SOURCES ${_common_sources} ${_map_sources} LIBS -lyaml-cpp -lpng)
kinonav_add_parser_fuzzer(fuzz_movingai_map movingai MovingAiFuzz.cpp SOURCES ${_common_sources} ${_map_sources} LIBS -lyaml-cpp -lpng)
kinonav_add_parser_fuzzer(fuzz_robot_yaml robot RobotYamlFuzz.cpp
  SOURCES ${_common_sources} "${_src}/robot/RobotModel.cpp" "${_src}/robot/VelocityLimits.cpp" LIBS -lyaml-cpp)
kinonav_add_parser_fuzzer(fuzz_trajectory_csv trajectory TrajectoryCsvFuzz.cpp
  SOURCES ${_common_sources} "${_src}/trajectory/Trajectory.cpp" LIBS -lyaml-cpp)
kinonav_add_parser_fuzzer(fuzz_scenario scenario ScenarioFuzz.cpp
  SOURCES ${_common_sources} ${_map_sources} ${_navigation_scenario_sources} LIBS -lyaml-cpp -lpng)
