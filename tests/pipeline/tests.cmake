# test_pipeline: TebRefinePlanner's tests load the teb_refine plugin modules (ompl_plugins/teb_refine)
# and use the kinodynamic test problems of tests/planning (KinodynamicTestSupport.h).
if(TARGET test_pipeline)
  add_dependencies(test_pipeline kinonav_plugin_teb_refine kinonav_plugin_geometric_teb_refine)
  target_compile_definitions(test_pipeline PRIVATE KINONAV_PLUGIN_BUILD_DIR="${PROJECT_BINARY_DIR}/plugins")
  target_include_directories(test_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/tests/planning)
endif()
