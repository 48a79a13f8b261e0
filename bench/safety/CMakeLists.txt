mthrl_add_bench(apf_bench SOURCES apf_bench.cpp
                PLUGINS mthrl_env_highway mthrl_guidance_hybrid_quintic mthrl_safety_apf)
mthrl_add_bench(apf_calibration SOURCES apf_calibration.cpp
                PLUGINS mthrl_env_highway mthrl_guidance_hybrid_quintic mthrl_policy_pac
                        mthrl_policy_td3 mthrl_policy_rule mthrl_safety_apf)
