# MTHRL-H (Table I): the paper's hierarchy without the safety mechanism. A parameterized
# actor-critic (pac: MP-DQN, prototype sizes [256, 128], lr 1e-4, gamma 0.95, batch 128) picks a
# lane option and a target distance at most every 1 s (Eq. 17); hybrid_quintic maps it to 21
# quintic path points (Sec. IV-A); TD3 tracks them every 0.1 s. Both levels train jointly
# (Algorithm 1); the low level's target at a termination uses the guidance of the high-level
# target policy (Eq. 7, 15).
include: [envs/highway_paper.yaml, parts/paper_runner.yaml, parts/td3_low.yaml]
guidance: {plugin: hybrid_quintic}
high: {plugin: pac}
runner: {low_bootstrap: high_target_guidance}
