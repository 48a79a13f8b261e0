# MTHRL-HS without the K terms of R_s (Eq. 20); every other part as in mthrl_hs.yaml.
include: ../mthrl_hs.yaml
safety: {risk_reward: false}
