mthrl_add_plugin(sac KIND policy SOURCES sac.cpp sac_learner.cpp TESTS sac_test.cpp)
