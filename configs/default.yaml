# The demo of README command 1: the best method available (MTHRL-H, configs/mthrl_h.yaml, at the
# prototype's sizes) on a budget that trains in about two and a half minutes on a 2-core machine
# (measured: 600 episodes took 3m10s and reached a validation TR of 62 with 40% of episodes
# crashing), then `mthrl eval` runs the 100 test episodes of the paper's protocol. The paper's
# budget is 2,000 episodes: expect a demo policy that drives, but far from the paper's row.
include: mthrl_h.yaml
runner:
  episodes: 450
  eval_every: 150
  eval_episodes: 5
  checkpoint_every: 150
