# The demo of README command 1: the best method available (MTHRL-H, configs/mthrl_h.yaml, at the
# prototype's sizes) on a budget that trains in about two minutes on a 2-core machine, then
# `mthrl eval` runs the 100 test episodes of the paper's protocol. The paper's budget is 2,000
# episodes: expect a demo policy that has only begun to learn.
include: mthrl_h.yaml
runner:
  episodes: 150
  eval_every: 50
  eval_episodes: 5
  checkpoint_every: 50
