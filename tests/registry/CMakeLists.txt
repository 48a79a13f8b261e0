mthrl_add_test(registry_test SOURCES registry_test.cpp)
add_dependencies(registry_test mthrl_fixtures)

# The lifetime suites get their own processes: what a test maps stays mapped for the process.
mthrl_add_test(lifetime_test SOURCES lifetime_test.cpp)
add_dependencies(lifetime_test mthrl_fixtures)
