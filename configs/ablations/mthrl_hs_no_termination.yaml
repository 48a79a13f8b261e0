# MTHRL-HS without the safety-aware termination C (Eq. 12); every other part as in mthrl_hs.yaml.
include: ../mthrl_hs.yaml
safety: {termination: false}
