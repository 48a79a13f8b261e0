mthrl_add_test(hash_test SOURCES fnv1a_test.cpp)
