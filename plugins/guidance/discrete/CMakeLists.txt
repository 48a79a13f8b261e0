mthrl_add_plugin(discrete KIND guidance
  SOURCES discrete.cpp discrete_guidance.cpp
  TESTS discrete_test.cpp)
