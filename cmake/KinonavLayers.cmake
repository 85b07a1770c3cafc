# One library per layer: sources src/<layer>/*.cpp, headers include/kinonav/<layer>/*.h.
# Sources are globbed so that adding a file to a layer needs no edit here.
set(KINONAV_LAYER_TARGETS "")

set(KINONAV_WARNING_FLAGS -Wall -Wextra -Wpedantic)
if(KINONAV_WARNINGS_AS_ERRORS)
  list(APPEND KINONAV_WARNING_FLAGS -Werror)
endif()

function(kinonav_add_layer layer)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp")
  set(target kinonav_${layer})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    target_compile_options(${target} PRIVATE ${KINONAV_WARNING_FLAGS})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} INTERFACE ${ARG_PUBLIC_DEPS})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer})
  endif()
  add_library(kinonav::${layer} ALIAS ${target})
  set(KINONAV_LAYER_TARGETS ${KINONAV_LAYER_TARGETS} ${target} PARENT_SCOPE)
endfunction()

# tests/<layer>/*Test.cpp become one GoogleTest executable test_<layer>.
function(kinonav_add_layer_tests layer)
  file(GLOB sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/${layer}/*Test.cpp")
  if(NOT sources)
    return()
  endif()
  set(target test_${layer})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE kinonav::${layer} kinonav_test_support GTest::gtest_main GTest::gmock)
  target_compile_options(${target} PRIVATE ${KINONAV_WARNING_FLAGS})
  gtest_discover_tests(${target}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    PROPERTIES LABELS "${layer}"
    DISCOVERY_TIMEOUT 60)
endfunction()
