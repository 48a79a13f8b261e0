# Sources of the shared RL utilities (mthrl/rl), included by core/CMakeLists.txt.
list(APPEND MTHRL_RL_SOURCES
     src/rl/epsilon_greedy.cpp
     src/rl/experience.cpp
     src/rl/n_step.cpp
     src/rl/net_keys.cpp
     src/rl/noise.cpp
     src/rl/replay_buffer.cpp
     src/rl/replay_options.cpp
     src/rl/rng.cpp
     src/rl/running_stats.cpp
     src/rl/schedule.cpp
     src/rl/state_io.cpp
     src/rl/target_sync.cpp
     src/rl/train_cadence.cpp)
# Helpers of the td3/ppo/sac plugins.
list(APPEND MTHRL_RL_SOURCES src/rl/action_scaling.cpp src/rl/critic_ensemble.cpp
     src/rl/tagged_replay.cpp)
# The base of the off-policy actor-critic learners (td3, sac) and their shared options.
list(APPEND MTHRL_RL_SOURCES src/rl/actor_critic_options.cpp src/rl/off_policy_actor_critic.cpp)
# Rollout storage with GAE of the ppo plugin.
list(APPEND MTHRL_RL_SOURCES src/rl/rollout_buffer.cpp)
