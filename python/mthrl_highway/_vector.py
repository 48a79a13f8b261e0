"""VectorEnv: N highway envs stepped in one call."""

import numpy as np

from . import _core
from ._seeding import EpisodeSeeds
from ._spaces import action_space, observation_space

try:  # Gymnasium's name for the autoreset mode, where it is installed
    from gymnasium.vector import AutoresetMode
    _NEXT_STEP = AutoresetMode.NEXT_STEP
except ImportError:
    _NEXT_STEP = "NextStep"


class VectorEnv:
    """N envs of one config, stepped together in C++ with the GIL released (one thread: other
    Python threads run meanwhile). The API is Gymnasium's VectorEnv (1.x) with its default
    "next step" autoreset: the step() after env i ended resets it, ignoring its action, and
    reports its first observation with reward 0 and both flags false.

    reset(seed=s) gives env i the seed s + i; its k-th later episode has seed s + i + k N, so env
    i reproduces a single HighwayEnv reset with those seeds.

    The returned arrays (observations (N, ...) float32, rewards float64, terminated, truncated
    bool, info["elapsed_steps"] int64) are views of buffers the vector env owns: no copy and no
    allocation per step; the next reset() or step() overwrites them."""

    metadata = {"autoreset_mode": _NEXT_STEP}

    def __init__(self, config=None, num_envs=1):
        self._env = _core.VectorEnv(config, int(num_envs))
        self.num_envs = self._env.num_envs
        spec = _core.check_config(config)
        self.single_observation_space = observation_space(spec)
        self.single_action_space = action_space(spec)
        self.observation_space = observation_space(spec, batch=self.num_envs)
        self.action_space = action_space(spec, batch=self.num_envs)
        self._obs = self._env.observations()
        self._rewards = self._env.rewards()
        self._terminated = self._env.terminated()
        self._truncated = self._env.truncated()
        self._info = {"elapsed_steps": self._env.elapsed_steps()}
        self._seeds = EpisodeSeeds()

    def reset(self, *, seed=None, options=None):
        """Resets every env: ``(observations, info)``."""
        if options:
            raise ValueError("VectorEnv.reset takes no options")
        base = self._seeds.next(seed)
        if base + self.num_envs > 2**64:
            raise ValueError(f"seed {base} + num_envs does not fit 64 bits")
        self._env.reset(base)
        return self._obs, self._info

    def step(self, actions):
        """``actions`` (N, 2): ``(observations, rewards, terminated, truncated, info)``."""
        self._env.step(np.asarray(actions, dtype=np.float64))
        return self._obs, self._rewards, self._terminated, self._truncated, self._info

    def close(self):
        pass
