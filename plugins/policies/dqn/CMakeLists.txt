mthrl_add_plugin(dqn KIND policy
  SOURCES dqn.cpp dqn_policy.cpp q_network.cpp
  TESTS dqn_test.cpp)
if(TARGET dqn_test)
  # Eigen's AVX-512 kernels trip GCC 12's -Wmaybe-uninitialized (GCC bug 105593).
  target_compile_options(dqn_test PRIVATE -Wno-maybe-uninitialized)
endif()
target_compile_options(mthrl_policy_dqn PRIVATE -Wno-maybe-uninitialized)
