# MTHRL-HS without the low-level correction (Eq. 10); every other part as in mthrl_hs.yaml.
include: ../mthrl_hs.yaml
safety: {low_correction: false}
