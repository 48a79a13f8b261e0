mthrl_add_plugin(ppo KIND policy
  SOURCES ppo.cpp ppo_learner.cpp ppo_loss.cpp
  TESTS ppo_test.cpp ppo_loss_test.cpp)
if(TARGET ppo_test)
  # The policy tests' shared helpers: tests/support/policy_testing.hpp.
  target_include_directories(ppo_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
