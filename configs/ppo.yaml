# PPO (Table I): the flat baseline, steering and acceleration every 0.1 s from the state alone,
# with the paper authors' settings for it (docs/algorithms.md): the ppo plugin's defaults
# (256-256 leaky ReLU, tanh mean, log-std -1, rollouts of 8192, 32 epochs x 16 minibatches, lr
# 4e-4, c_v 0.25, c_e 0, gamma 0.95, lambda 0.95).
include: [envs/highway_paper.yaml, parts/paper_runner.yaml]
low: {plugin: ppo}
