# Calibration of K_th (plugins/safety/apf/README.md): the untrained MTHRL-HS hierarchy, with the
# APF module measuring only (every part off), for the risk in the seconds before its collisions.
include: ../mthrl_hs.yaml
safety:
  high_correction: false
  low_correction: false
  termination: false
  risk_reward: false
runner: {episodes: 0}
