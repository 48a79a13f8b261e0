# MTHRL-HS (Table I): MTHRL-H (mthrl_h.yaml) with the hierarchical safety mechanism of Sec. III-C:
# the APF risk severity K of the guidance (Eq. 21-22), the high-level correction (Eq. 8-9), the
# low-level correction towards the IDM + Stanley prior (Eq. 10), the safety-aware termination C
# (Eq. 12) and the K terms of R_s (Eq. 20). eta ramps 0 -> 0.9 over the first 80% of training and
# holds 0.9 in evaluation; K_th is calibrated (plugins/safety/apf/README.md, "Calibration").
include: mthrl_h.yaml
safety: {plugin: apf}
