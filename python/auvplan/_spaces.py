"""The observation and action spaces: gymnasium.spaces.Box when gymnasium is importable,
otherwise a small look-alike with the same attributes and methods that AuvEnv uses."""

import numpy as np

try:  # pragma: no cover - depends on what is installed
    import gymnasium as _gymnasium

    Box = _gymnasium.spaces.Box
    EnvBase = _gymnasium.Env
    HAVE_GYMNASIUM = True
except ImportError:
    _gymnasium = None
    HAVE_GYMNASIUM = False

    class Box:
        """A box [low, high] of float arrays, as gymnasium.spaces.Box describes one."""

        def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
            self.dtype = np.dtype(dtype)
            if shape is None:
                shape = np.shape(low)
            self.shape = tuple(int(s) for s in shape)
            self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
            if np.any(self.low > self.high):
                raise ValueError("Box: low must not exceed high")
            self._rng = np.random.default_rng(seed)

        def seed(self, seed=None):
            self._rng = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            """Uniform in the box where it is bounded; standard normal where it is not."""
            bounded = np.isfinite(self.low) & np.isfinite(self.high)
            out = self._rng.standard_normal(self.shape)
            lo = np.where(bounded, self.low, 0.0)
            hi = np.where(bounded, self.high, 0.0)
            out = np.where(bounded, self._rng.uniform(lo, hi), out)
            return out.astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return (
                x.shape == self.shape
                and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low))
                and bool(np.all(x <= self.high))
            )

        __contains__ = contains

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

        def __eq__(self, other):
            return (
                isinstance(other, Box)
                and self.shape == other.shape
                and self.dtype == other.dtype
                and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high)
            )

    class EnvBase:
        """Stands in for gymnasium.Env: what a wrapper or trainer expects to find."""

        metadata = {"render_modes": []}
        render_mode = None
        spec = None

        @property
        def unwrapped(self):
            return self

        def close(self):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *args):
            self.close()
            return False
