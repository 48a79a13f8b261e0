mthrl_add_bench(guidance_bench SOURCES guidance_bench.cpp
                PLUGINS mthrl_guidance_hybrid_quintic mthrl_guidance_discrete
                        mthrl_guidance_continuous mthrl_env_highway)
mthrl_add_bench(guidance_training_bench SOURCES guidance_training_bench.cpp
                PLUGINS mthrl_guidance_hybrid_quintic mthrl_env_highway mthrl_policy_td3)
mthrl_add_bench(guidance_share_bench SOURCES guidance_share_bench.cpp
                PLUGINS mthrl_guidance_hybrid_quintic mthrl_guidance_discrete
                        mthrl_guidance_continuous mthrl_env_highway)
mthrl_add_bench(guidance_curvature_frequency_bench SOURCES curvature_frequency_bench.cpp
                PLUGINS mthrl_guidance_hybrid_quintic mthrl_env_highway mthrl_policy_rule)
