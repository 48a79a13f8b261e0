# The determinism hash of a short MTHRL-H run (Box2D-style): it holds on any x86-64 machine only
# in a build without -march=native and without floating-point contraction, the `determinism`
# preset (MTHRL_PORTABLE_NUMERICS=ON); elsewhere the comparison is skipped and the hash printed.
mthrl_add_test(determinism_test SOURCES determinism_test.cpp
               PLUGINS mthrl_env_highway mthrl_guidance_hybrid_quintic mthrl_policy_pac
                       mthrl_policy_td3)
target_compile_definitions(determinism_test
                           PRIVATE MTHRL_PORTABLE_NUMERICS=$<BOOL:${MTHRL_PORTABLE_NUMERICS}>)
target_compile_options(determinism_test PRIVATE -Wno-maybe-uninitialized)  # GCC bug 105593
