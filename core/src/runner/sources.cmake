# The multi-timescale runner of Algorithm 1 (include/mthrl/runner/).
list(APPEND MTHRL_RUNNER_SOURCES
     src/runner/checkpoint.cpp
     src/runner/checkpoint_file.cpp
     src/runner/crash_point.cpp
     src/runner/episode_progress.cpp
     src/runner/high_action_map.cpp
     src/runner/hierarchy.cpp
     src/runner/progress_log.cpp
     src/runner/runner.cpp
     src/runner/runner_options.cpp
     src/runner/scene_snapshot.cpp
     src/runner/segment.cpp
     src/runner/shaping.cpp
     src/runner/training.cpp)
