# cmake --install: headers, layer libraries, CLI, plugins, robots, maps and a package config so that
# find_package(kinonav) + target_link_libraries(app kinonav::kinonav) works downstream.
# (The CLI installs itself in src/cli, plugin modules in ompl_plugins/.)
include(CMakePackageConfigHelpers)
set(KINONAV_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/kinonav")

install(DIRECTORY include/kinonav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ${KINONAV_LAYER_TARGETS} kinonav EXPORT kinonavTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT kinonavTargets NAMESPACE kinonav:: DESTINATION ${KINONAV_INSTALL_CMAKEDIR})
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kinonav/robots)
install(DIRECTORY maps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/kinonav/maps)

# Paths the config file reports, relative to the install prefix (the package is relocatable).
set(KINONAV_CONFIG_PLUGIN_DIR "${CMAKE_INSTALL_LIBDIR}/kinonav/plugins")
set(KINONAV_CONFIG_DATA_DIR "${CMAKE_INSTALL_DATADIR}/kinonav")
configure_package_config_file(cmake/kinonavConfig.cmake.in
  "${PROJECT_BINARY_DIR}/kinonavConfig.cmake" INSTALL_DESTINATION ${KINONAV_INSTALL_CMAKEDIR}
  PATH_VARS KINONAV_CONFIG_PLUGIN_DIR KINONAV_CONFIG_DATA_DIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/kinonavConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/kinonavConfig.cmake" "${PROJECT_BINARY_DIR}/kinonavConfigVersion.cmake"
  DESTINATION ${KINONAV_INSTALL_CMAKEDIR})
