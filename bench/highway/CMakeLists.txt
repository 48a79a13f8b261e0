# The highway simulator's throughput: highway-env's fast-v0 and v0 set-ups, the paper scenario,
# and scaling with the number of vehicles (against the quadratic highway-env-style loops).
set(highway_dir ${PROJECT_SOURCE_DIR}/plugins/envs/highway)
mthrl_add_bench(highway_bench
  SOURCES
    highway_bench.cpp
    ${highway_dir}/env_config.cpp ${highway_dir}/environment.cpp ${highway_dir}/highway_scene.cpp
    ${highway_dir}/road.cpp ${highway_dir}/lane_occupancy.cpp ${highway_dir}/idm_mobil.cpp
    ${highway_dir}/collisions.cpp ${highway_dir}/simulation.cpp ${highway_dir}/spawn.cpp
    ${highway_dir}/kinematics_observation.cpp ${highway_dir}/paper_observation.cpp
    ${highway_dir}/highway_env_reward.cpp ${highway_dir}/paper_reward.cpp ${highway_dir}/env_state.cpp)
target_include_directories(highway_bench PRIVATE ${highway_dir})
