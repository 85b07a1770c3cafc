kinonav_add_planner_plugin(grid_astar SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/GridAStarPlugin.cpp)
