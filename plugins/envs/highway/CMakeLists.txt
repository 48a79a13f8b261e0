mthrl_add_plugin(highway KIND env
  SOURCES
    highway.cpp env_config.cpp environment.cpp highway_scene.cpp
    road.cpp lane_occupancy.cpp idm_mobil.cpp collisions.cpp simulation.cpp spawn.cpp
    kinematics_observation.cpp paper_observation.cpp highway_env_reward.cpp paper_reward.cpp
    csv_table.cpp init_csv.cpp replay.cpp env_state.cpp
  TESTS
    replay_test.cpp dynamics_reference_test.cpp traffic_test.cpp env_test.cpp io_test.cpp
    driving_models_test.cpp env_state_test.cpp
  LIBS CLI11::CLI11)
