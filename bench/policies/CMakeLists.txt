# Updates/s of the policy learners at the network sizes of docs/algorithms.md (one thread).
set(policies_dir ${PROJECT_SOURCE_DIR}/plugins/policies)
mthrl_add_bench(continuous_learners_bench SOURCES continuous_learners_bench.cpp
                ${policies_dir}/td3/td3_learner.cpp ${policies_dir}/sac/sac_learner.cpp)
target_include_directories(continuous_learners_bench PRIVATE ${policies_dir})
target_compile_definitions(continuous_learners_bench PRIVATE EIGEN_DONT_PARALLELIZE)
# pac and dqn (bench/policies/pac_dqn_bench.cpp).
mthrl_add_bench(pac_dqn_bench SOURCES pac_dqn_bench.cpp
                ${policies_dir}/pac/pac_policy.cpp ${policies_dir}/pac/hybrid_critic.cpp
                ${policies_dir}/pac/parameter_space.cpp ${policies_dir}/pac/inverting_gradients.cpp
                ${policies_dir}/dqn/dqn_policy.cpp ${policies_dir}/dqn/q_network.cpp)
target_include_directories(pac_dqn_bench PRIVATE ${policies_dir})
target_compile_definitions(pac_dqn_bench PRIVATE EIGEN_DONT_PARALLELIZE)
target_compile_options(pac_dqn_bench PRIVATE -Wno-maybe-uninitialized)
# ppo (bench/policies/ppo_bench.cpp).
mthrl_add_bench(ppo_bench SOURCES ppo_bench.cpp ${policies_dir}/ppo/ppo_learner.cpp
                ${policies_dir}/ppo/ppo_loss.cpp)
target_include_directories(ppo_bench PRIVATE ${policies_dir})
target_compile_definitions(ppo_bench PRIVATE EIGEN_DONT_PARALLELIZE)
target_compile_options(ppo_bench PRIVATE -Wno-maybe-uninitialized)
