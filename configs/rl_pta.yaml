# RL-PTA (Table I): one parameterized actor-critic (pac, the same prototype settings as MTHRL's
# high level) over {left, keep, right} x (path length x_d, acceleration) every 0.1 s (n_max = 1:
# not multi-timescale). hybrid_quintic turns each choice into a quintic path, Stanley steers
# along it, and the P-AC's acceleration is executed (docs/algorithms.md, baselines table).
include: [envs/highway_paper.yaml, parts/paper_runner.yaml]
guidance: {plugin: hybrid_quintic, acceleration_parameter: true}
high: {plugin: pac}
low: {plugin: rule, controller: stanley_acceleration}
runner: {n_max: 1}
