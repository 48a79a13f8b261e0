"""Box spaces: gymnasium.spaces.Box where gymnasium is importable, else a small stand-in."""

import numpy as np

try:
    import gymnasium
except ImportError:  # the module works without gymnasium
    gymnasium = None


class Box:
    """A box [low, high] of the given shape and dtype (the part of gymnasium.spaces.Box that
    mthrl_highway needs, for when gymnasium is not installed)."""

    def __init__(self, low, high, shape, dtype, seed=None):
        self.shape = tuple(int(d) for d in shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        """A uniform sample of the box (the space's own generator, see seed())."""
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def make_box(low, high, shape, dtype):
    """gymnasium.spaces.Box when available, else Box."""
    if gymnasium is not None:
        shape = tuple(shape)
        return gymnasium.spaces.Box(
            low=np.broadcast_to(np.asarray(low, dtype=dtype), shape),
            high=np.broadcast_to(np.asarray(high, dtype=dtype), shape),
            shape=shape, dtype=dtype)
    return Box(low, high, shape, dtype)


def observation_space(spec, batch=None):
    """The normalised observation: float32 in [-1, 1]."""
    shape = tuple(spec["observation_shape"])
    if batch is not None:
        shape = (batch,) + shape
    return make_box(-1.0, 1.0, shape, np.float32)


def action_space(spec, batch=None):
    """[steering (rad), acceleration (m/s^2)] within the config's action bounds."""
    high = np.array([spec["max_steering"], spec["max_acceleration"]], dtype=np.float64)
    shape = (2,)
    if batch is not None:
        high = np.tile(high, (batch, 1))
        shape = (batch, 2)
    return make_box(-high, high, shape, np.float64)
