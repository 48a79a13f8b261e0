# The low level of MTHRL-H/HS, MHRL-I and Class-HRL: TD3 with the paper authors' prototype
# hyperparameters (docs/algorithms.md, "Prototype numbers"): actor and critic [256, 128], actor
# lr 1e-5 and critic lr 1e-4 decayed linearly to a quarter, buffer 20k, batch 128, gamma 0.95,
# training from 500 transitions on, every 2 steps. The decay lengths are the paper's budget:
# 2,000 episodes of at most 1,000 steps, one critic update every 2 steps (1M), the actor every
# second one (policy_delay 2: 500k).
low:
  plugin: td3
  actor: {hidden: [256, 128], lr: 1.0e-5, lr_final: 2.5e-6, lr_decay_steps: 500000}
  critic: {hidden: [256, 128], lr: 1.0e-4, lr_final: 2.5e-5, lr_decay_steps: 1000000}
  buffer_size: 20000
  batch_size: 128
  gamma: 0.95
  train: {start: 500, every: 2}
