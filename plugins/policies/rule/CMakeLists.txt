mthrl_add_plugin(rule KIND policy
  SOURCES rule.cpp rule_policy.cpp rule_controllers.cpp
  TESTS rule_test.cpp)
if(TARGET rule_test)
  # The policy tests' shared helpers: tests/support/policy_testing.hpp.
  target_include_directories(rule_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
