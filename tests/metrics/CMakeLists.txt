# The Table II metrics: the episode accumulator, statistics over episodes and seeds, the writers.
mthrl_add_test(metrics_test SOURCES episode_metrics_test.cpp statistics_test.cpp
                                    result_table_test.cpp logs_test.cpp
                                    step_distributions_test.cpp)
