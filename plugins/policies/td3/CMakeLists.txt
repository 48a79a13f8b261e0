mthrl_add_plugin(td3 KIND policy
  SOURCES td3.cpp td3_learner.cpp
  TESTS td3_test.cpp)
