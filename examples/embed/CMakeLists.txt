# An OMPL application that uses an installed kinonav:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<kinonav prefix> && cmake --build build-embed
cmake_minimum_required(VERSION 3.22)
project(kinonav_embed_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(kinonav 0.1 REQUIRED)

add_executable(embed_example main.cpp)
target_link_libraries(embed_example PRIVATE kinonav::kinonav)
# Where the installed planner plugins are, for PlannerRegistry::addPluginDirectory().
target_compile_definitions(embed_example PRIVATE KINONAV_PLUGIN_DIR="${KINONAV_PLUGIN_DIR}")
