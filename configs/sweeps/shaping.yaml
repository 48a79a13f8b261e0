# The smallest change to the paper's reward that makes a low level follow its guidance
# (docs/results.md, "The learned low levels do not use the acceleration"): R^l (Eq. 20) has no
# term for the path, so the tuned MTHRL-HS drives up to 2 m off its lane's centre (CDD 1.0 m
# against the paper's 0.07) and straddles lane boundaries while a slower leader closes in. The
# training-only guidance tracking term of the shaping section (docs/runner.md) charges the
# lateral distance to the guidance path; TR stays the paper's score. On the tuning seed 10, as
# the tuning runs (500 episodes, validated every 50), and on a second tuning seed, 11 (neither
# is one of the seeds 0-4 of table2.yaml):
#   none       no shaping: at seed 10 the tuning's mthrl_hs-risk1 run again
#   track0.2   0.2 per metre
#   track1     1 per metre
# and the training-only violation term, which makes a collision cost -50 instead of -10 (at the
# discount 0.95, braking to match a leader slower by dv costs 5 dv in R_c, more than a collision
# at -10 for dv above about 5 m/s):
#   viol-40        violation -40
#   track1-viol-40 both
#
#   mthrl sweep configs/sweeps/shaping.yaml --out results/shaping
set: [runner.episodes=500, runner.eval_every=50]
eval: {episodes: 20, seed_base: 1000000}
configs: [../mthrl_hs_tuned.yaml]
seeds: [10, 11]
variants:
  none: []
  track0.2: [shaping.guidance_tracking=0.2]
  track1: [shaping.guidance_tracking=1]
  viol-40: [shaping.violation=-40]
  track1-viol-40: [shaping.guidance_tracking=1, shaping.violation=-40]
