find_package(GTest REQUIRED)
include(GoogleTest)

add_library(kinonav_test_support STATIC support/TestSupport.cpp support/ProgramRun.cpp)
target_include_directories(kinonav_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(kinonav_test_support PUBLIC kinonav::common GTest::gtest)
target_compile_definitions(kinonav_test_support PUBLIC
  KINONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KINONAV_SHARED_MAPS_DIR="${KINONAV_SHARED_MAPS_DIR}"
  KINONAV_BINARY_DIR="${PROJECT_BINARY_DIR}")

foreach(layer common robot trajectory map render collision planning optimization pipeline benchmarking bridge navigation)
  kinonav_add_layer_tests(${layer})
endforeach()

# CLI tests run the built programs; they also see the CLI's own sources for its helpers.
file(GLOB cli_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*Test.cpp")
if(cli_test_sources)
  add_executable(test_cli ${cli_test_sources})
  target_link_libraries(test_cli PRIVATE kinonav::kinonav kinonav_test_support GTest::gtest_main)
  add_dependencies(test_cli kinonav_cli)
  target_compile_definitions(test_cli PRIVATE KINONAV_CLI="$<TARGET_FILE:kinonav_cli>")
  gtest_discover_tests(test_cli WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
endif()

file(GLOB extra_cmake CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake")
foreach(f ${extra_cmake})
  include(${f})
endforeach()
