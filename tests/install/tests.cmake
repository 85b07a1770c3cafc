# Install kinonav into a temporary prefix, then configure, build and run examples/embed against it
# (label "install"; part of `make test`).
add_test(NAME install.embed_example
  COMMAND ${CMAKE_COMMAND}
    -DKINONAV_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DEXAMPLE_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/embed
    -DWORK_DIR=${PROJECT_BINARY_DIR}/install-test
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${CMAKE_CURRENT_LIST_DIR}/RunEmbedExample.cmake)
set_tests_properties(install.embed_example PROPERTIES LABELS install TIMEOUT 900 RUN_SERIAL TRUE)
