mthrl_add_test(config_test SOURCES schema_test.cpp composer_test.cpp key_spec_test.cpp
                           key_table_test.cpp resolved_test.cpp)
add_dependencies(config_test mthrl_fixtures)
