"""Reference trajectories (x_ref, y_ref, z_ref, psi_ref) evaluated on a time grid.

Every generator is a frozen dataclass with ``__call__(t) -> ndarray of shape (len(t), 4)``; the
columns follow :data:`quadfmu.names.REFERENCE`. The runner evaluates the reference once, on the
whole grid ``t_k = k*h``, before the loop.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import libm


#: π/3 correctly rounded (= Rust's ``core::f64::consts::FRAC_PI_3``); ``math.pi / 3`` is one ulp
#: below it, a difference the sliding-mode loops would amplify.
FRAC_PI_3 = 1.0471975511965979


def _stack(x: np.ndarray, y: np.ndarray, z: np.ndarray, psi: np.ndarray) -> np.ndarray:
    """Stack four equally long columns into an (N, 4) array."""
    return np.column_stack([x, y, z, psi]).astype(float)


def _times(t) -> np.ndarray:
    """Coerce a scalar or sequence of times to a 1-D float array."""
    return np.atleast_1d(np.asarray(t, dtype=float))


@dataclass(frozen=True)
class Helix:
    """The paper's helical climb: x = r cos(wt), y = r sin(wt), z = climb*t + z0, psi fixed."""

    radius: float = 1.0
    omega: float = 0.5
    climb: float = 0.2
    z0: float = 2.0
    psi: float = FRAC_PI_3

    def __call__(self, t) -> np.ndarray:
        t = _times(t)
        wt = self.omega * t
        return _stack(
            self.radius * libm.cos(wt),
            self.radius * libm.sin(wt),
            self.climb * t + self.z0,
            np.full_like(t, self.psi),
        )


@dataclass(frozen=True)
class Hover:
    """A fixed point (x, y, z) with fixed yaw."""

    x: float = 0.0
    y: float = 0.0
    z: float = 1.0
    psi: float = 0.0

    def __call__(self, t) -> np.ndarray:
        t = _times(t)
        return _stack(*(np.full_like(t, v) for v in (self.x, self.y, self.z, self.psi)))


@dataclass(frozen=True)
class Step:
    """Steps from ``start`` to ``end`` (x, y, z) at ``t_step`` (the new value holds for t >= t_step)."""

    start: tuple[float, float, float] = (0.0, 0.0, 0.0)
    end: tuple[float, float, float] = (1.0, 1.0, 1.0)
    t_step: float = 1.0
    psi: float = 0.0

    def __call__(self, t) -> np.ndarray:
        t = _times(t)
        after = t >= self.t_step
        cols = [np.where(after, e, s) for s, e in zip(self.start, self.end)]
        return _stack(*cols, np.full_like(t, self.psi))


@dataclass(frozen=True)
class FigureEight:
    """Lemniscate of Gerono: x = a sin(wt), y = (a/2) sin(2wt), at constant height and yaw.

    Starts at the origin of the horizontal plane (x = y = 0 at t = 0) with velocity (a w, a w).
    """

    a: float = 1.0
    omega: float = 0.5
    z: float = 1.0
    psi: float = 0.0

    def __call__(self, t) -> np.ndarray:
        t = _times(t)
        wt = self.omega * t
        return _stack(
            self.a * libm.sin(wt),
            0.5 * self.a * libm.sin(2.0 * wt),
            np.full_like(t, self.z),
            np.full_like(t, self.psi),
        )
