mthrl_add_bench(runner_bench SOURCES runner_bench.cpp
                PLUGINS mthrl_env_highway mthrl_guidance_hybrid_quintic mthrl_policy_pac
                        mthrl_policy_td3 mthrl_safety_apf)
