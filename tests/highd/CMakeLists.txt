# The highD recording format of the core (read, validate, derive, write, lane conventions), and
# the round trip highway -> export-highd -> highd replay, which needs both env plugins' internals.
mthrl_add_test(highd_format_test SOURCES format_test.cpp)
