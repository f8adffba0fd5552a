"""Observation and action spaces for cartpole.gym: gymnasium.spaces.Box when gymnasium is
importable, otherwise Box below, a small stand-in with the same attributes and semantics (shape,
dtype, low, high, sample(), contains(), seed(), np_random), so code written against Gymnasium's
Box runs either way. gymnasium is not a Debian package and cartpole does not require it."""

import numpy as np

try:  # pragma: no cover - depends on the machine
    from gymnasium.spaces import Box as _GymnasiumBox
except ImportError:  # the stand-in below
    _GymnasiumBox = None


class Box:
    """A box in R^n: every value x with low <= x <= high elementwise (bounds may be infinite).

    Box(low, high, shape=None, dtype=np.float64, seed=None): low and high are scalars (then
    `shape` is required) or arrays of one shape. sample() draws uniformly where both bounds are
    finite, normally where both are infinite, and exponentially from the finite bound where one is
    (Gymnasium's rule); contains(x) is True for an array of this shape, castable to dtype, within the
    bounds."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.ndim(low) > 0 else np.shape(high)
        self.shape = tuple(int(n) for n in shape)
        self.low = np.full(self.shape, low, dtype=self.dtype) if np.ndim(low) == 0 else np.asarray(low, self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype) if np.ndim(high) == 0 else np.asarray(high, self.dtype)
        if self.low.shape != self.shape or self.high.shape != self.shape:
            raise ValueError(f"Box: low {self.low.shape} and high {self.high.shape} must have the shape {self.shape}")
        if np.any(self.low > self.high):
            raise ValueError("Box: low must not exceed high")
        self._np_random = None
        self.seed(seed)

    @property
    def np_random(self):
        """The numpy Generator sample() draws from."""
        return self._np_random

    def seed(self, seed=None):
        """Reseeds sample()'s generator; returns [seed] as Gymnasium does."""
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A random element of the box."""
        bounded_low, bounded_high = np.isfinite(self.low), np.isfinite(self.high)
        out = np.empty(self.shape, dtype=np.float64)
        both = bounded_low & bounded_high
        out[both] = self._np_random.uniform(self.low[both], self.high[both])
        neither = ~bounded_low & ~bounded_high
        out[neither] = self._np_random.normal(size=int(neither.sum()))
        low_only = bounded_low & ~bounded_high
        out[low_only] = self.low[low_only] + self._np_random.exponential(size=int(low_only.sum()))
        high_only = ~bounded_low & bounded_high
        out[high_only] = self.high[high_only] - self._np_random.exponential(size=int(high_only.sum()))
        return out.astype(self.dtype)

    def contains(self, x):
        """True when x is an array (or scalar, for shape ()) of this shape within the bounds."""
        try:
            x = np.asarray(x)
        except (TypeError, ValueError):
            return False
        if x.shape != self.shape or not np.can_cast(x.dtype, self.dtype):
            return False
        return bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def make_box(low, high, shape, dtype=np.float64):
    """gymnasium.spaces.Box when gymnasium is importable, else the stand-in Box."""
    box_type = _GymnasiumBox if _GymnasiumBox is not None else Box
    return box_type(low=low, high=high, shape=shape, dtype=dtype)
