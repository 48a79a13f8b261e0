mthrl_add_plugin(continuous KIND guidance
  SOURCES continuous.cpp continuous_guidance.cpp
  TESTS continuous_test.cpp)
