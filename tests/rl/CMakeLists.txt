mthrl_add_test(rl_test
               SOURCES epsilon_greedy_test.cpp
                       experience_test.cpp
                       n_step_test.cpp
                       noise_test.cpp
                       replay_buffer_test.cpp
                       rng_test.cpp
                       running_stats_test.cpp
                       schedule_test.cpp
                       state_io_test.cpp
                       target_sync_test.cpp
                       train_cadence_test.cpp)
# Eigen's AVX-512 kernels trip GCC 12's -Wmaybe-uninitialized (GCC bug 105593).
target_compile_options(rl_test PRIVATE -Wno-maybe-uninitialized)
# The rollout buffer with GAE of the ppo plugin.
mthrl_add_test(rl_rollout_buffer_test SOURCES rollout_buffer_test.cpp)
target_compile_options(rl_rollout_buffer_test PRIVATE -Wno-maybe-uninitialized)
