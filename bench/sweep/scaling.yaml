# The workload of bench/sweep's second case: configs/sweeps/smoke.yaml's runs (MTHRL-HS and
# MTHRL-H, 200 training episodes of at most 20 s, 10 test episodes) over 4 seeds instead of 2:
# 8 runs for 2 workers, as a real sweep has more runs than workers (table2.yaml: 40), so that
# uneven runs even out.
configs: [../../configs/mthrl_hs.yaml, ../../configs/mthrl_h.yaml]
seeds: [0, 1, 2, 3]
set: [runner.episodes=200, runner.eval_every=0, env.duration=20]
eval: {episodes: 10, set: [env.duration=20]}
