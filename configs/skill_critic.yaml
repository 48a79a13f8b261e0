# Skill-Critic (Table I): a continuous high-level actor-critic (TD3 over the `continuous`
# guidance's target point, normalised) at a fixed interval of 1 s, and a TD3 low level whose
# target at a termination mixes in the high level's value: y = r + gamma [(1 - beta) Q_low' +
# beta Q_high'] (docs/algorithms.md).
include: [envs/highway_paper.yaml, parts/paper_runner.yaml, parts/td3_low.yaml]
guidance: {plugin: continuous}
high:
  plugin: td3
  actor: {hidden: [256, 128]}
  critic: {hidden: [256, 128]}
  gamma: 0.95
  batch_size: 128
  buffer_size: 20000
  train: {start: 500}
runner: {low_bootstrap: high_value}
