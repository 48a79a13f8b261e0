# A sweep that checks the machinery, not the methods: MTHRL-HS and MTHRL-H (the paper's pair, of
# about equal cost) x 2 seeds on a small budget (200 training episodes of at most 20 s: both
# learners train, no validation; 10 test episodes of at most 20 s). Measured: about 40 s with 2
# workers on 2 cores.
#
#   mthrl sweep configs/sweeps/smoke.yaml --workers 2
configs: [../mthrl_hs.yaml, ../mthrl_h.yaml]
seeds: [0, 1]
set: [runner.episodes=200, runner.eval_every=0, env.duration=20]
eval: {episodes: 10, set: [env.duration=20]}
