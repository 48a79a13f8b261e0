"""Registration of the presets with gymnasium, where it is importable."""

from ._presets import HIGHWAY_FAST_V0, HIGHWAY_V0, PAPER

GYMNASIUM_IDS = {
    "mthrl/highway-v0": HIGHWAY_V0,
    "mthrl/highway-fast-v0": HIGHWAY_FAST_V0,
    "mthrl/highway-paper-v0": PAPER,
}


def register_with_gymnasium():
    """Registers GYMNASIUM_IDS (idempotent); False when gymnasium is not installed. The envs
    truncate by themselves (``duration``), so no TimeLimit is added."""
    try:
        import gymnasium
    except ImportError:
        return False
    for env_id, config in GYMNASIUM_IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="mthrl_highway._env:HighwayEnv",
                               kwargs={"config": dict(config)})
    return True
