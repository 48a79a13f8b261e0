mthrl_add_plugin(hybrid_quintic KIND guidance
  SOURCES hybrid_quintic.cpp hybrid_quintic_guidance.cpp quintic_bvp.cpp
  TESTS hybrid_quintic_test.cpp quintic_bvp_test.cpp
  LIBS Ceres::ceres)
