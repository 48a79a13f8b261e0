# The SDK's small value types (bounds.hpp, param_layout.hpp).
mthrl_add_test(sdk_test SOURCES bounds_test.cpp param_layout_test.cpp)
