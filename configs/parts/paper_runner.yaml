# The paper's training protocol (Sec. V): 2,000 episodes, a high-level decision every n_max = 10
# low-level steps at most (T_l = 0.1 s, so at most every 1 s), R_vio = -10 (the weight of f_v in
# Eq. 20; the paper gives no value for R_vio itself), validation every 100 episodes.
runner:
  episodes: 2000
  n_max: 10
  r_vio: -10
  eval_every: 100
  eval_episodes: 10
  checkpoint_every: 100
