mthrl_add_plugin(rule KIND policy
  SOURCES rule.cpp rule_policy.cpp rule_controllers.cpp
  TESTS rule_test.cpp)
