# Updates/s of the policy learners at the network sizes of spec/algorithms.md (one thread).
set(policies_dir ${PROJECT_SOURCE_DIR}/plugins/policies)
mthrl_add_bench(continuous_learners_bench SOURCES continuous_learners_bench.cpp
                ${policies_dir}/td3/td3_learner.cpp ${policies_dir}/sac/sac_learner.cpp)
target_include_directories(continuous_learners_bench PRIVATE ${policies_dir})
target_compile_definitions(continuous_learners_bench PRIVATE EIGEN_DONT_PARALLELIZE)
