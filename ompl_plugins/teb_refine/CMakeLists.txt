# One source, two modules: the decorator for control problems (teb_refine) and for geometric ones
# (geometric_teb_refine).
kinonav_add_planner_plugin(teb_refine SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/TebRefinePlugin.cpp LIBRARIES kinonav::pipeline)
target_compile_definitions(kinonav_plugin_teb_refine PRIVATE KINONAV_TEB_REFINE_GEOMETRIC=0)
kinonav_add_planner_plugin(geometric_teb_refine SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/TebRefinePlugin.cpp
  LIBRARIES kinonav::pipeline)
target_compile_definitions(kinonav_plugin_geometric_teb_refine PRIVATE KINONAV_TEB_REFINE_GEOMETRIC=1)
