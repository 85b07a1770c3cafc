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

# kinonav-simrobot: the robot-side peer of the driver bridge.
file(GLOB simrobot_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/simrobot/*.cpp")
if(simrobot_sources)
  # It shares the strict option parser (and bundled-data lookup) of the kinonav program.
  add_executable(kinonav_simrobot ${simrobot_sources} "${CMAKE_CURRENT_SOURCE_DIR}/kinonav/CommandLine.cpp")
  set_target_properties(kinonav_simrobot PROPERTIES OUTPUT_NAME kinonav-simrobot RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
  target_link_libraries(kinonav_simrobot PRIVATE kinonav::kinonav)
  target_compile_options(kinonav_simrobot PRIVATE ${KINONAV_WARNING_FLAGS})
  target_compile_definitions(kinonav_simrobot PRIVATE
    KINONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KINONAV_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/kinonav")
  install(TARGETS kinonav_simrobot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# kinonav-faultylink: a relay with network faults between the bridge and a motion host.
file(GLOB faultylink_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/faultylink/*.cpp")
if(faultylink_sources)
  add_executable(kinonav_faultylink ${faultylink_sources} "${CMAKE_CURRENT_SOURCE_DIR}/kinonav/CommandLine.cpp")
  set_target_properties(kinonav_faultylink PROPERTIES OUTPUT_NAME kinonav-faultylink RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
  target_link_libraries(kinonav_faultylink PRIVATE kinonav::kinonav)
  target_compile_options(kinonav_faultylink PRIVATE ${KINONAV_WARNING_FLAGS})
  target_compile_definitions(kinonav_faultylink PRIVATE
    KINONAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KINONAV_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/kinonav")
  install(TARGETS kinonav_faultylink RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
