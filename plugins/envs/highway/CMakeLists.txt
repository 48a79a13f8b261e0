# The simulator (road, traffic, collisions, scenarios, observations, rewards, the Env, the highD
# export), shared by the plugin, its tests, bench/highway and the highd round-trip test.
add_library(highway_sim OBJECT
  env_config.cpp environment.cpp env_state.cpp highway_scene.cpp
  road.cpp lane_occupancy.cpp idm_mobil.cpp collisions.cpp simulation.cpp spawn.cpp
  kinematics_observation.cpp highway_env_reward.cpp command_line.cpp export_highd.cpp)
target_link_libraries(highway_sim PUBLIC mthrl::core PRIVATE CLI11::CLI11)
target_include_directories(highway_sim INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

mthrl_add_plugin(highway KIND env
  SOURCES highway.cpp csv_table.cpp init_csv.cpp replay.cpp
  TESTS
    replay_test.cpp dynamics_reference_test.cpp traffic_test.cpp env_test.cpp io_test.cpp
    driving_models_test.cpp env_state_test.cpp
  LIBS CLI11::CLI11 highway_sim)
