mthrl_add_test(config_test SOURCES schema_test.cpp composer_test.cpp key_spec_test.cpp
                           resolved_test.cpp)
target_include_directories(config_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(config_test mthrl_fixtures)
