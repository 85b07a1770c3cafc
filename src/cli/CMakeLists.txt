# The kinonav program: main + one source file per subcommand (each registers itself).
file(GLOB kinonav_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/kinonav/*.cpp")
add_executable(kinonav_cli ${kinonav_cli_sources})
set_target_properties(kinonav_cli PROPERTIES OUTPUT_NAME kinonav RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
target_link_libraries(kinonav_cli PRIVATE kinonav::kinonav nlohmann_json::nlohmann_json)
target_compile_options(kinonav_cli PRIVATE ${KINONAV_WARNING_FLAGS})
target_compile_definitions(kinonav_cli PRIVATE
  KINONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KINONAV_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/kinonav"
  KINONAV_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/kinonav/plugins")
install(TARGETS kinonav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# A helper program of the bridge from the sources in <folder>/: it shares the strict option parser
# (and bundled-data lookup) of the kinonav program.
function(kinonav_add_cli_tool target output folder)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(${target} ${sources} "${CMAKE_CURRENT_SOURCE_DIR}/kinonav/CommandLine.cpp")
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${output} RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
  target_link_libraries(${target} PRIVATE kinonav::kinonav)
  target_compile_options(${target} PRIVATE ${KINONAV_WARNING_FLAGS})
  target_compile_definitions(${target} PRIVATE
    KINONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KINONAV_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/kinonav")
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# kinonav-simrobot: the robot-side peer of the driver bridge.
kinonav_add_cli_tool(kinonav_simrobot kinonav-simrobot simrobot)
# kinonav-faultylink: a relay with network faults between the bridge and a motion host.
kinonav_add_cli_tool(kinonav_faultylink kinonav-faultylink faultylink)
