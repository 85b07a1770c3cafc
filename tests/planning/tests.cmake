# Planner plugins for test_planning: the real modules (ompl_plugins/) and two broken test modules.
kinonav_add_planner_plugin(test_no_factory SOURCES ${CMAKE_CURRENT_LIST_DIR}/plugins/NoFactoryPlugin.cpp
  OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/test-plugins" NO_INSTALL)
kinonav_add_planner_plugin(test_wrong_abi SOURCES ${CMAKE_CURRENT_LIST_DIR}/plugins/WrongAbiPlugin.cpp
  OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/test-plugins" NO_INSTALL)
if(TARGET test_planning)
  get_property(kinonav_plugins GLOBAL PROPERTY KINONAV_PLUGIN_TARGETS)
  add_dependencies(test_planning ${kinonav_plugins} kinonav_plugin_test_no_factory kinonav_plugin_test_wrong_abi)
  target_compile_definitions(test_planning PRIVATE
    KINONAV_PLUGIN_BUILD_DIR="${PROJECT_BINARY_DIR}/plugins"
    KINONAV_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/test-plugins")
  target_link_libraries(test_planning PRIVATE ${CMAKE_DL_LIBS})
endif()

# The randomized planner property tests on the real maps, with more maps and queries (label long).
if(TARGET test_planning)
  add_test(NAME planning.property_sweep COMMAND test_planning --gtest_filter=PlannerProperties.*
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(planning.property_sweep PROPERTIES LABELS long TIMEOUT 3600
                       ENVIRONMENT KINONAV_PROPERTY_SWEEP=1)
endif()
