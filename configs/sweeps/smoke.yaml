# A sweep that checks the machinery, not the methods: 2 methods x 2 seeds on a tiny budget
# (4 training episodes of at most 20 s, 5 test episodes of at most 20 s), well under 2 minutes
# on 2 cores.
#
#   mthrl sweep configs/sweeps/smoke.yaml --workers 2
configs: [../mthrl_h.yaml, ../ppo.yaml]
seeds: [0, 1]
set: [runner.episodes=4, runner.eval_every=0, env.duration=20]
eval: {episodes: 5, set: [env.duration=20]}
