# Integration suites that cross plugin boundaries.
mthrl_add_test(guidance_tracking_test SOURCES guidance_tracking_test.cpp)
