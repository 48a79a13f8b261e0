# Class-HRL (Table I): a value-based lane decision (Double DQN) and an actor-critic (TD3) for
# continuous control, both every 0.1 s (n_max = 1: not multi-timescale).
include: [envs/highway_paper.yaml, parts/paper_runner.yaml, parts/td3_low.yaml]
guidance: {plugin: discrete}
high: {plugin: dqn}
runner: {n_max: 1}
