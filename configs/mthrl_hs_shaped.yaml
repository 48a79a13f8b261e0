# MTHRL-HS, tuned and shaped (docs/results.md, "Smallest changes to the reward"): the tuned
# MTHRL-HS (mthrl_hs_tuned.yaml) trained with two terms that the paper's R^l (Eq. 20) lacks, in
# the training reward only (the shaping section, docs/runner.md; TR stays the paper's score):
# minus 1 per metre of lateral distance to the guidance path (R^l does not pay the low level for
# following its guidance), and -40 more at a violation (at the discount 0.95 a collision at -10
# is cheaper than braking). Picked on validation over the tuning seeds 10 and 11
# (configs/sweeps/shaping.yaml) among no shaping, either term alone, and both.
include: mthrl_hs_tuned.yaml
shaping:
  guidance_tracking: 1
  violation: -40
