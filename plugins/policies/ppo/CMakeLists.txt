mthrl_add_plugin(ppo KIND policy
  SOURCES ppo.cpp ppo_learner.cpp ppo_loss.cpp
  TESTS ppo_test.cpp ppo_loss_test.cpp)
