# MHRL-I (Table I): a DQN over discrete lane behaviours (left, keep, right) at most every 1 s,
# an actor-critic (TD3, the same prototype settings as MTHRL's low level) tracking them every
# 0.1 s; multi-timescale, trained jointly with the same Eq. 15 target as MTHRL-H.
include: [envs/highway_paper.yaml, parts/paper_runner.yaml, parts/td3_low.yaml]
guidance: {plugin: discrete}
high: {plugin: dqn}
