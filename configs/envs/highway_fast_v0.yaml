# highway-env's highway-fast-v0 (1.12.1) with ContinuousAction: the configuration of the parity
# fixtures in tests/fixtures/highway-env/.
env:
  plugin: highway
  scenario: highway_env
  parity: "on"
  lanes: 3
  simulation_frequency: 5
  policy_frequency: 1
  duration: 30
  terminate_off_road: false
  action:
    max_steering: 0.7853981633974483  # pi/4
    max_acceleration: 5
  observation: kinematics
  reward:
    model: highway_env
  highway_env:
    vehicles_count: 20
    others_check_collisions: false
