mthrl_add_test(cli_test SOURCES cli_test.cpp doc_examples_test.cpp)
# Runs the real host binary against the fixture plugins.
add_dependencies(cli_test mthrl mthrl_fixtures)
# The suites over every shipped plugin and config are skipped in builds of a subset of plugins.
if(MTHRL_ONLY_PLUGINS)
  target_compile_definitions(cli_test PRIVATE MTHRL_ALL_PLUGINS=0)
else()
  target_compile_definitions(cli_test PRIVATE MTHRL_ALL_PLUGINS=1)
endif()
