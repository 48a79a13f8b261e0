# Integration suites that cross plugin boundaries.
mthrl_add_test(guidance_tracking_test SOURCES guidance_tracking_test.cpp)
mthrl_add_test(guidance_highway_test SOURCES guidance_highway_test.cpp
               PLUGINS mthrl_env_highway mthrl_guidance_hybrid_quintic)
mthrl_add_test(guidance_reuse_test SOURCES guidance_reuse_test.cpp
               PLUGINS mthrl_guidance_hybrid_quintic mthrl_guidance_discrete
                       mthrl_guidance_continuous)
