# The render tests read the PNGs they write back with Cairo to check pixel colours.
if(TARGET test_render)
  target_link_libraries(test_render PRIVATE PkgConfig::Cairo)
endif()
# The viewer tests parse the page's JSON island back.
if(TARGET test_render)
  target_link_libraries(test_render PRIVATE nlohmann_json::nlohmann_json)
endif()
