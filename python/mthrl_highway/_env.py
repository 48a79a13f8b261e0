"""HighwayEnv: one highway env, Gymnasium's Env API."""

from . import _core
from ._seeding import EpisodeSeeds
from ._spaces import action_space, observation_space

try:
    import gymnasium
    _Base = gymnasium.Env
except ImportError:  # the module works without gymnasium
    gymnasium = None
    _Base = object


class HighwayEnv(_Base):
    """The highway env. ``config`` is None (the plugin's defaults: the paper's scenario) or a dict
    of the YAML ``env:`` keys, e.g. ``mthrl_highway.HIGHWAY_FAST_V0``; a bad key or value raises
    ValueError with the same message as the YAML checks.

    Actions are ``[steering (rad), acceleration (m/s^2)]`` in physical units (highway-env's
    ContinuousAction takes normalised ``[acceleration, steering]``: see docs/python.md).

    Observations are float32 NumPy arrays that view a buffer owned by the env: no copy and no
    allocation per step, but the next reset() or step() overwrites the array returned before.
    Keep one with ``obs.copy()``, or pass ``copy_observations=True`` to get a fresh array each
    time (one allocation per step).
    """

    metadata = {"render_modes": []}

    def __init__(self, config=None, copy_observations=False, render_mode=None, _core_env=None):
        if render_mode is not None:
            raise ValueError("mthrl_highway does not render (record traces with `mthrl eval "
                             f"--record` instead); got render_mode={render_mode!r}")
        self._env = _core_env if _core_env is not None else _core.Env(config)
        spec = self._env.spec()
        self.observation_space = observation_space(spec)
        self.action_space = action_space(spec)
        self.render_mode = None
        self._copy = copy_observations
        self._obs = self._env.observation()
        self._seeds = EpisodeSeeds()

    @classmethod
    def from_yaml(cls, path, copy_observations=False):
        """The env of the ``env:`` section of a YAML experiment file (its includes composed);
        errors name the file, line and column."""
        return cls(copy_observations=copy_observations, _core_env=_core.Env.from_yaml(str(path)))

    def _observation(self):
        return self._obs.copy() if self._copy else self._obs

    def reset(self, *, seed=None, options=None):
        """Starts an episode: ``(obs, info)``. The same seed gives the same episode.

        ``options={"init_csv": path}`` starts instead from every vehicle of a highway-env
        ``*_init.csv`` (the reference fixtures' format; the seed is then unused)."""
        options = dict(options or {})
        init_csv = options.pop("init_csv", None)
        if options:
            raise ValueError(f"unknown reset option(s) {sorted(options)}; known: ['init_csv']")
        episode_seed = self._seeds.next(seed)  # checks the seed
        if gymnasium is not None:
            # seeds self.np_random, as Gymnasium expects (with a Python int: it takes no others)
            super().reset(seed=None if seed is None else episode_seed)
        if init_csv is not None:
            self._env.reset_from_init_csv(str(init_csv))
        else:
            self._env.reset(episode_seed)
        return self._observation(), self._env.info()

    def step(self, action):
        """One control period: ``(obs, reward, terminated, truncated, info)``. The action is
        clipped to action_space; a NaN/inf or a wrong size raises ValueError and changes
        nothing."""
        reward, terminated, truncated, info = self._env.step(action)
        return self._observation(), reward, terminated, truncated, info

    def vehicles(self):
        """Every vehicle (row 0 = the ego) as a float64 array of VEHICLE_COLUMNS: x, y, heading,
        speed, lane_id, target_lane_id (NaN for the ego), crashed, and the acc_cmd, steer_cmd
        the last frame integrated. A new array per call."""
        return self._env.vehicles()

    def render(self):
        return None

    def close(self):
        pass
