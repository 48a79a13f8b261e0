# MHRL-I, tuned (docs/results.md, "Tuning"): mhrl_i.yaml with the discount of both levels 0.99
# instead of the prototype's 0.95 (its TD3 low level, deciding every 0.1 s, then looks about 10 s
# ahead instead of 2), its pick on validation (configs/sweeps/tuning.yaml, seed 10) among the
# settings as they are, learning rates x 3, target networks' Polyak rate 0.001, and this.
include: mhrl_i.yaml
high: {gamma: 0.99}
low: {gamma: 0.99}
