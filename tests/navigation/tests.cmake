# The longer closed-loop scenario runs (label long; `make test` leaves them out): their discovered
# copies skip themselves unless KINONAV_LONG_TESTS is set, as it is for this entry.
if(TARGET test_navigation)
  add_test(NAME navigation_long_scenarios
    COMMAND test_navigation --gtest_filter=ScenarioRunnerLong.*:ClosedLoopSpeedLong.*
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(navigation_long_scenarios PROPERTIES
    LABELS "navigation;long" ENVIRONMENT KINONAV_LONG_TESTS=1 TIMEOUT 1200)
endif()
# RunViewTest parses the viewer's JSON.
if(TARGET test_navigation)
  target_link_libraries(test_navigation PRIVATE nlohmann_json::nlohmann_json)
endif()
