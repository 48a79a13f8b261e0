# Calibration of K_th (plugins/safety/apf/README.md): ordinary IDM + Stanley driving. The
# hierarchy of MTHRL-HS with the rule prior as its low level, under an untrained high level, and
# the APF module measuring only (every part off), so that K^h and K^l are recorded per step.
include: [../envs/highway_paper.yaml, ../parts/paper_runner.yaml]
guidance: {plugin: hybrid_quintic}
high: {plugin: pac}
low: {plugin: rule, controller: idm_stanley, target_speed: 18}
safety:
  plugin: apf
  high_correction: false
  low_correction: false
  termination: false
  risk_reward: false
runner: {episodes: 0}
