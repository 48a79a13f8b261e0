# MTHRL-HS, tuned (docs/results.md, "Tuning"): mthrl_hs.yaml with the risk weight of R_s (Eq. 20)
# 1 instead of the paper's 5, the smallest change that lets it learn to drive here. With 5, every
# step pays up to -5 (K^h + K^l) for the guidance's risk while an episode that ends pays it no
# more, so the policy learns to leave the road in its first second (the faithful rows of
# docs/results.md). Picked on validation (configs/sweeps/tuning.yaml, seed 10) among 5, 1 and
# 0.2; its learner keeps MTHRL-H's settings, whose own tuning picked them as they are.
include: mthrl_hs.yaml
safety: {risk_weight: 1}
