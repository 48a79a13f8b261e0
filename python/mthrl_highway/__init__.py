"""mthrl's highway env (highway-env 1.12.1 equivalent, in C++) as a Gymnasium-style Python module.

    import mthrl_highway
    env = mthrl_highway.HighwayEnv(mthrl_highway.HIGHWAY_FAST_V0)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step([0.0, 1.0])  # [steering, acceleration]

Configs are dicts with the keys of a YAML ``env:`` section, checked by the same schema (a bad
key or value raises ValueError with the schema's message). Where gymnasium is importable,
HighwayEnv is a gymnasium.Env and the presets are registered as ``mthrl/highway-v0``,
``mthrl/highway-fast-v0`` and ``mthrl/highway-paper-v0``. See docs/python.md.
"""

from ._core import VEHICLE_COLUMNS, ConfigError
from ._env import HighwayEnv
from ._presets import HIGHWAY_FAST_V0, HIGHWAY_V0, PAPER
from ._registration import GYMNASIUM_IDS, register_with_gymnasium
from ._spaces import Box
from ._vector import VectorEnv

__all__ = [
    "Box",
    "ConfigError",
    "GYMNASIUM_IDS",
    "HIGHWAY_FAST_V0",
    "HIGHWAY_V0",
    "HighwayEnv",
    "PAPER",
    "VEHICLE_COLUMNS",
    "VectorEnv",
    "register_with_gymnasium",
]

register_with_gymnasium()
