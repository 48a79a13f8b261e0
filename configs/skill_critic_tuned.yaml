# Skill-Critic, tuned (docs/results.md, "Tuning"): skill_critic.yaml with the Polyak rate of both
# levels' target networks 0.001 instead of the prototype's 0.005, its pick on validation
# (configs/sweeps/tuning.yaml, seed 10) among the settings as they are, learning rates x 3,
# this, and discounts 0.99.
include: skill_critic.yaml
high: {target: {tau: 0.001}}
low: {target: {tau: 0.001}}
