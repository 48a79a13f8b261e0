# The runner of Algorithm 1: its rules on hand-built cases, and its loop on the real plugins.
mthrl_add_test(runner_unit_test SOURCES segment_test.cpp high_action_map_test.cpp
                                       scene_snapshot_test.cpp shaping_test.cpp)
mthrl_add_test(runner_test SOURCES runner_test.cpp
               PLUGINS mthrl_env_highway mthrl_guidance_hybrid_quintic mthrl_policy_td3
                       mthrl_policy_pac mthrl_safety_apf)
if(TARGET runner_test)  # absent when MTHRL_ONLY_PLUGINS leaves a plugin out
  target_compile_options(runner_test PRIVATE -Wno-maybe-uninitialized)  # GCC bug 105593 (Eigen)
endif()
