# The rule reference: IDM (v0 = v* = 18 m/s) and Stanley on the ego lane's centreline, the
# conservative prior of the paper's low-level safety correction. It learns nothing, so
# `mthrl eval configs/idm_stanley.yaml` evaluates it directly; every learned method must beat it.
include: envs/highway_paper.yaml
low: {plugin: rule, controller: idm_stanley, target_speed: 18}
runner: {episodes: 0}
