# The workload of bench/sweep's third case: bench/sweep/scaling.yaml's runs over 8 seeds: 16 runs
# for 2 workers, 8 each, nearer the shape of configs/sweeps/table2.yaml (41 runs for 2 workers),
# where the last run's tail weighs less.
configs: [../../configs/mthrl_hs.yaml, ../../configs/mthrl_h.yaml]
seeds: [0, 1, 2, 3, 4, 5, 6, 7]
set: [runner.episodes=200, runner.eval_every=0, env.duration=20]
eval: {episodes: 10, set: [env.duration=20]}
