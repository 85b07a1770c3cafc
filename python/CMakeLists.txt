# The kinonav Python module: kinonav/__init__.py + the pybind11 extension kinonav/_kinonav.
# Build tree: ${PROJECT_BINARY_DIR}/python/kinonav (PYTHONPATH=${PROJECT_BINARY_DIR}/python);
# cmake --install: <prefix>/${KINONAV_PYTHON_INSTALL_DIR}/kinonav.

# The interpreter's site-packages relative to an install prefix: Debian's python3 reads
# <prefix>/lib/python3.X/dist-packages for /usr/local (posix_local), others lib/python3.X/site-packages.
execute_process(
  COMMAND "${Python3_EXECUTABLE}" -c
    "import sysconfig,sys;p=sysconfig.get_path('platlib');v='%d.%d'%sys.version_info[:2];print('lib/python3/dist-packages' if p.startswith('/usr/lib/python3/') else ('lib/python'+v+'/dist-packages' if 'dist-packages' in p else 'lib/python'+v+'/site-packages'))"
  OUTPUT_VARIABLE _kinonav_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(KINONAV_PYTHON_INSTALL_DIR "${_kinonav_site}" CACHE STRING
    "Where cmake --install puts the kinonav Python package, relative to the prefix")

file(GLOB kinonav_python_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
pybind11_add_module(kinonav_python MODULE ${kinonav_python_sources})
set_target_properties(kinonav_python PROPERTIES OUTPUT_NAME _kinonav
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/python/kinonav")
target_link_libraries(kinonav_python PRIVATE kinonav::kinonav)
target_compile_options(kinonav_python PRIVATE ${KINONAV_WARNING_FLAGS})
# The static layers' symbols stay inside the module (as for the planner plugins).
target_link_options(kinonav_python PRIVATE "LINKER:--exclude-libs,ALL")

# Build tree: plugins from build/plugins, data from the source tree.
set(KINONAV_PY_PLUGIN_DIR "${PROJECT_BINARY_DIR}/plugins")
set(KINONAV_PY_DATA_DIR "${PROJECT_SOURCE_DIR}")
configure_file(paths.py.in "${PROJECT_BINARY_DIR}/python/kinonav/_paths.py" @ONLY)
configure_file(kinonav/__init__.py "${PROJECT_BINARY_DIR}/python/kinonav/__init__.py" COPYONLY)

# Installed: paths relative to the package folder (the prefix is relocatable).
set(_kinonav_pkg "${KINONAV_PYTHON_INSTALL_DIR}/kinonav")
file(RELATIVE_PATH KINONAV_PY_PLUGIN_DIR "/root/${_kinonav_pkg}" "/root/${CMAKE_INSTALL_LIBDIR}/kinonav/plugins")
file(RELATIVE_PATH KINONAV_PY_DATA_DIR "/root/${_kinonav_pkg}" "/root/${CMAKE_INSTALL_DATADIR}/kinonav")
configure_file(paths.py.in "${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py" @ONLY)
install(TARGETS kinonav_python LIBRARY DESTINATION "${_kinonav_pkg}")
install(FILES kinonav/__init__.py "${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py" DESTINATION "${_kinonav_pkg}")
