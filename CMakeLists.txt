cmake_minimum_required(VERSION 3.22)
project(kinonav VERSION 0.1.0 LANGUAGES CXX C)

# Release with debug info unless the caller chooses otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # layer libraries also go into plugin modules
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(KINONAV_BUILD_TESTS "Build the test suite" ON)
option(KINONAV_BUILD_BENCHMARKS "Build Google Benchmark micro-benchmarks" ON)
option(KINONAV_WARNINGS_AS_ERRORS "Treat warnings as errors" OFF)
set(KINONAV_SANITIZE "" CACHE STRING "Sanitizers for the whole build, e.g. 'address;undefined' (preset asan)")

if(KINONAV_SANITIZE)
  list(JOIN KINONAV_SANITIZE "," _kinonav_sanitizers)
  add_compile_options(-fsanitize=${_kinonav_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${_kinonav_sanitizers})
  # Eigen stops assuming glibc's 16-byte-aligned malloc under ASan (__SANITIZE_ADDRESS__) and then
  # frees with its own offset scheme; OMPL's prebuilt library frees the same Eigen objects (e.g.
  # RealVectorRandomLinearProjectionEvaluator's matrix) with plain free(): "attempting free on
  # address which was not malloc()-ed". Keep the library's assumption in the sanitizer build.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(KinonavDependencies)   # defines ompl::ompl and finds FCL, Ceres, yaml-cpp, Cairo, Boost
include(KinonavLayers)         # kinonav_add_layer(), kinonav_add_layer_tests()
include(GNUInstallDirs)

# Real public maps live beside the project (../shared/maps); tests skip clearly when absent.
get_filename_component(KINONAV_SHARED_MAPS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/maps" ABSOLUTE)

# Layers, bottom to top. A layer links only layers listed before it.
kinonav_add_layer(common       PUBLIC_DEPS Eigen3::Eigen yaml-cpp)
kinonav_add_layer(robot        PUBLIC_DEPS kinonav::common)
kinonav_add_layer(trajectory   PUBLIC_DEPS kinonav::common)
kinonav_add_layer(map          PUBLIC_DEPS kinonav::common kinonav::robot PRIVATE_DEPS PNG::PNG)
kinonav_add_layer(render       PUBLIC_DEPS kinonav::map kinonav::trajectory PRIVATE_DEPS PkgConfig::Cairo)
# The HTML viewer's page (viewer/*.html, .js, .css) is embedded into render at build time.
set(KINONAV_VIEWER_FILES "${CMAKE_CURRENT_SOURCE_DIR}/viewer/view.html" "${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js"
                         "${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.css")
set(KINONAV_VIEWER_ASSETS "${CMAKE_CURRENT_BINARY_DIR}/generated/ViewerAssets.cpp")
add_custom_command(OUTPUT "${KINONAV_VIEWER_ASSETS}"
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${KINONAV_VIEWER_ASSETS}" "-DINPUTS=${KINONAV_VIEWER_FILES}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedViewer.cmake"
  DEPENDS ${KINONAV_VIEWER_FILES} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedViewer.cmake"
  COMMENT "Embedding the viewer page" VERBATIM)
target_sources(kinonav_render PRIVATE "${KINONAV_VIEWER_ASSETS}")
# nlohmann_json is header-only: its headers only (as for benchmarking).
target_include_directories(kinonav_render PRIVATE
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
kinonav_add_layer(collision    PUBLIC_DEPS kinonav::map kinonav::robot ompl::ompl fcl)
kinonav_add_layer(optimization PUBLIC_DEPS kinonav::collision kinonav::trajectory ompl::ompl Ceres::ceres)
kinonav_add_layer(planning     PUBLIC_DEPS kinonav::collision kinonav::trajectory ompl::ompl
                               PRIVATE_DEPS Boost::filesystem ${CMAKE_DL_LIBS})
# PlannerRegistry searches the install plugin directory for bare plugin names.
target_compile_definitions(kinonav_planning PRIVATE
  KINONAV_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/kinonav/plugins")
# Plan, then refine with TEB (TebRefinePlanner) and the CLI's and Python's query (PlanQuery): the
# pieces that use both planning and optimization.
kinonav_add_layer(pipeline     PUBLIC_DEPS kinonav::planning kinonav::optimization)
# Benchmark harness: experiments, OMPL benchmark logs, Planner Arena databases, summaries.
kinonav_add_layer(benchmarking PUBLIC_DEPS kinonav::pipeline kinonav::render PRIVATE_DEPS SQLite::SQLite3)
# nlohmann_json is header-only: its headers only, so that the exported static libraries need no JSON
# target (plan.json in pipeline, run.json in navigation, summaries in benchmarking).
foreach(_json_layer benchmarking pipeline)
  target_include_directories(kinonav_${_json_layer} PRIVATE
    $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
endforeach()
kinonav_add_layer(bridge       PUBLIC_DEPS kinonav::robot kinonav::trajectory Threads::Threads)
kinonav_add_layer(navigation   PUBLIC_DEPS kinonav::pipeline kinonav::bridge kinonav::render)
target_include_directories(kinonav_navigation PRIVATE
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)

# The umbrella target downstream code links: kinonav::kinonav.
add_library(kinonav INTERFACE)
add_library(kinonav::kinonav ALIAS kinonav)
target_link_libraries(kinonav INTERFACE ${KINONAV_LAYER_TARGETS})

add_subdirectory(src/cli)
add_subdirectory(ompl_plugins)

# The kinonav Python module (pybind11): on by default when Python 3 and pybind11 are found.
# Debian's python3 (numpy, pytest, pybind11 from scripts/debian-packages.txt), not a pyenv one on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(Python3_FOUND AND pybind11_FOUND)
  set(_kinonav_python_default ON)
else()
  set(_kinonav_python_default OFF)
endif()
option(KINONAV_BUILD_PYTHON "Build the kinonav Python module (needs Python 3 and pybind11)" ${_kinonav_python_default})
if(KINONAV_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(KINONAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KINONAV_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(KinonavInstall)
