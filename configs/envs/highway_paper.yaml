# The paper's Highway-Env scenario (RA-L 2025, Sec. V): 3 lanes, V/C = 0.3, ego and traffic placed
# randomly ahead and behind, episodes of at most 100 s, control every 0.1 s. Every value here is
# the plugin's default, written out so the scenario reads in one place.
env:
  plugin: highway
  scenario: paper
  lanes: 3
  simulation_frequency: 10
  policy_frequency: 10
  duration: 100
  observation: paper
  paper:
    vc_ratio: 0.3
  reward:
    model: paper
    target_speed: 18
