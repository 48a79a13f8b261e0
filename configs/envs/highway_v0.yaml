# highway-env's highway-v0 (1.12.1): highway-fast-v0 with 4 lanes, 50 vehicles, 15 Hz
# simulation, collisions among all vehicles, 40 s episodes, and HighwayEnv's default ego_spacing
# of 2 (highway-fast-v0 sets 1.5).
include: highway_fast_v0.yaml
env:
  lanes: 4
  simulation_frequency: 15
  duration: 40
  highway_env:
    vehicles_count: 50
    ego_spacing: 2
    others_check_collisions: true
