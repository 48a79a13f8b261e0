mthrl_add_plugin(td3 KIND policy
  SOURCES td3.cpp td3_learner.cpp
  TESTS td3_test.cpp)
if(TARGET td3_test)
  # The policy tests' shared helpers: tests/support/policy_testing.hpp.
  target_include_directories(td3_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
