# Gen-H-RL, tuned (docs/results.md, "Tuning"): gen_h_rl.yaml with the Polyak rate of its DQN's
# target network 0.001 instead of the prototype's 0.005, its pick on validation
# (configs/sweeps/tuning.yaml, seed 10) among the settings as they are, the learning rate x 3,
# this, and the discount 0.99. (It beat the learning rate x 3 by 0.15 TR; both cut the
# collisions of the validation episodes from 80% to 57%.)
include: gen_h_rl.yaml
high: {target: {tau: 0.001}}
