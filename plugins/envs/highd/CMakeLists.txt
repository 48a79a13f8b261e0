# The replay env (recording index, replayed traffic, scene, the Env), shared by the plugin, its
# tests and bench/highd.
add_library(highd_replay OBJECT
  highd_config.cpp recording_index.cpp replay_traffic.cpp replay_scene.cpp highd_environment.cpp
  highd_state.cpp)
target_link_libraries(highd_replay PUBLIC mthrl::core)
target_include_directories(highd_replay INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

mthrl_add_plugin(highd KIND env
  SOURCES highd.cpp
  TESTS env_test.cpp
  LIBS highd_replay)
