# The longer budget that issue #18 asks for where a curve still rises at 2,000 episodes: the shaped
# MTHRL-HS (mthrl_hs_shaped.yaml: the tuned config plus the shaping terms; the tuned MTHRL-HS's
# training TR still climbs at 2,000 in table2.yaml) trained for 4,000 episodes at seed 0, then
# tested on Table II's protocol, as table2.yaml tests (100 episodes of at most 100 s at V/C 0.3,
# test seeds 0..99) and on the synthetic highD-format recordings (make them first: the export-highd
# command in table2.yaml). Everything else is the config's.
#
#   mthrl sweep configs/sweeps/long_budget.yaml --out results/long_budget
set: [runner.episodes=4000]
configs: [../mthrl_hs_shaped.yaml]
seeds: [0]
eval:
  episodes: 100
  seed_base: 0
  record: 2
  envs:
    highd: {episodes: 100, set: [env.path=data/highd-synthetic]}
