mthrl_add_plugin(pac KIND policy
  SOURCES pac.cpp pac_policy.cpp hybrid_critic.cpp parameter_space.cpp inverting_gradients.cpp
  TESTS pac_test.cpp pac_gradient_test.cpp)
# Eigen's AVX-512 kernels trip GCC 12's -Wmaybe-uninitialized (GCC bug 105593).
target_compile_options(mthrl_policy_pac PRIVATE -Wno-maybe-uninitialized)
if(TARGET pac_test)
  target_compile_options(pac_test PRIVATE -Wno-maybe-uninitialized)
endif()
