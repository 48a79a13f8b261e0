mthrl_add_plugin(apf KIND safety
  SOURCES apf.cpp apf_safety.cpp risk_field.cpp
  TESTS risk_field_test.cpp apf_safety_test.cpp)
