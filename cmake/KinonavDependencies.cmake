# Third-party dependencies (all from Debian 12 packages: scripts/debian-packages.txt).
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)
find_package(Ceres REQUIRED)
find_package(PNG REQUIRED)
find_package(Boost 1.71 REQUIRED COMPONENTS filesystem system program_options)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo fontconfig)  # fontconfig: FcFini at exit (render)

# OMPL 1.5's CMake config sets variables only, and its pkg-config file is broken on Debian:
# wrap the variables in an imported target.
find_package(ompl REQUIRED)
if(NOT TARGET ompl::ompl)
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()

# yaml-cpp 0.7 on Debian exports the target without a namespace.
if(NOT TARGET yaml-cpp AND TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp ALIAS yaml-cpp::yaml-cpp)
endif()
