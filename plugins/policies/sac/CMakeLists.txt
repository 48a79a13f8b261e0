mthrl_add_plugin(sac KIND policy SOURCES sac.cpp sac_learner.cpp TESTS sac_test.cpp)
if(TARGET sac_test)
  # The policy tests' shared helpers: tests/support/policy_testing.hpp.
  target_include_directories(sac_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
