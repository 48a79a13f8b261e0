# Gen-H-RL (Table I): a DQN over discrete behaviours (lane left/keep/right x faster/keep/slower)
# at most every 1 s, executed by highway-env's rule-based PID controller every 0.1 s
# (docs/algorithms.md). Only the high level learns.
include: [envs/highway_paper.yaml, parts/paper_runner.yaml]
guidance: {plugin: discrete, speed_options: true}
high: {plugin: dqn}
low: {plugin: rule, controller: pid}
