# The drive tests run kinonav-simrobot next to kinonav.
if(TARGET test_cli AND TARGET kinonav_simrobot)
  add_dependencies(test_cli kinonav_simrobot)
  target_compile_definitions(test_cli PRIVATE KINONAV_SIMROBOT="$<TARGET_FILE:kinonav_simrobot>")
endif()
# ... and through kinonav-faultylink.
if(TARGET test_cli AND TARGET kinonav_faultylink)
  add_dependencies(test_cli kinonav_faultylink)
  target_compile_definitions(test_cli PRIVATE KINONAV_FAULTYLINK="$<TARGET_FILE:kinonav_faultylink>")
endif()
