# Planner plugin modules (Boost.DLL): one module per ompl_plugins/<name>/ folder, each built into
# ${PROJECT_BINARY_DIR}/plugins/kinonav_<name>.so and installed into <prefix>/lib/kinonav/plugins.

# kinonav_add_planner_plugin(<name> SOURCES <src>... [LIBRARIES <lib>...] [OUTPUT_DIRECTORY <dir>] [NO_INSTALL])
# Links kinonav::planning statically with its symbols hidden (-Wl,--exclude-libs,ALL), so that the
# module exports only the two KINONAV_PLANNER_PLUGIN aliases and never interposes the host's kinonav.
function(kinonav_add_planner_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/plugins")
  endif()
  set(target kinonav_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE kinonav::planning ${ARG_LIBRARIES})
  target_compile_options(${target} PRIVATE ${KINONAV_WARNING_FLAGS})
  target_link_options(${target} PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME kinonav_${name} SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/kinonav/plugins)
    set_property(GLOBAL APPEND PROPERTY KINONAV_PLUGIN_TARGETS ${target})
  endif()
endfunction()

file(GLOB plugin_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir ${plugin_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
