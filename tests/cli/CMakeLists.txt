mthrl_add_test(cli_test SOURCES cli_test.cpp)
# Runs the real host binary against the fixture plugins.
add_dependencies(cli_test mthrl mthrl_fixtures)
