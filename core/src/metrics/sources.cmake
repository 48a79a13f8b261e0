# The metrics of the paper's Table II: the per-episode accumulator, statistics over episodes and
# seeds, and the episodes.csv, steps.csv, distributions.csv and table.{md,csv,tex} writers.
list(APPEND MTHRL_METRICS_SOURCES src/metrics/episode_summary.cpp src/metrics/episode_metrics.cpp
     src/metrics/statistics.cpp src/metrics/text_format.cpp src/metrics/episode_log.cpp
     src/metrics/step_log.cpp src/metrics/step_distributions.cpp src/metrics/result_table.cpp)
