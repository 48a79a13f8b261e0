# MTHRL-HS without the high-level correction (Eq. 8-9); every other part as in mthrl_hs.yaml.
include: ../mthrl_hs.yaml
safety: {high_correction: false}
