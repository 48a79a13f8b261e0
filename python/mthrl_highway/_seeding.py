"""Episode seeds: reset(seed=s) plays episode s; reset() then continues deterministically from s
(or from OS entropy when no seed was ever given), as Gymnasium's seeding does."""

import operator
import random


def _as_seed(seed):
    """An int in [0, 2**64) (NumPy integers too), else ValueError."""
    try:
        value = None if isinstance(seed, bool) else operator.index(seed)
    except TypeError:
        value = None
    if value is None or not 0 <= value < 2**64:
        raise ValueError(f"seed must be an int in [0, 2**64), got {seed!r}")
    return value


class EpisodeSeeds:
    def __init__(self):
        self._stream = None

    def next(self, seed):
        """The seed of the episode reset(seed=seed) starts."""
        if seed is not None:
            seed = _as_seed(seed)
            self._stream = random.Random(seed)
            return seed
        if self._stream is None:
            self._stream = random.Random()  # OS entropy
        return self._stream.getrandbits(63)
