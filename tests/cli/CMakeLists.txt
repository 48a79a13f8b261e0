mthrl_add_test(cli_test SOURCES cli_test.cpp)
target_include_directories(cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Runs the real host binary against the fixture plugins.
add_dependencies(cli_test mthrl mthrl_fixtures)
