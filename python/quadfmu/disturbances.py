"""Disturbance-acceleration profiles (d_x, d_y, d_z, d_phi, d_theta, d_psi) on a time grid.

Every profile is a frozen dataclass with ``__call__(t) -> ndarray of shape (len(t), 6)``; columns
follow :data:`quadfmu.names.DISTURBANCE` (m/s² for x, y, z; rad/s² for the angles).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import libm


def _times(t) -> np.ndarray:
    """Coerce a scalar or sequence of times to a 1-D float array."""
    return np.atleast_1d(np.asarray(t, dtype=float))


def _piecewise_step_sine_step(t: np.ndarray, amp: float, start_step: float) -> np.ndarray:
    """``amp`` on [start_step, 20), ``amp*sin(0.5t) + amp`` on [20, 30), ``-amp`` on [30, 40), else 0."""
    out = np.zeros_like(t)
    first = (t >= start_step) & (t < 20.0)
    sine = (t >= 20.0) & (t < 30.0)
    last = (t >= 30.0) & (t < 40.0)
    out[first] = amp
    out[sine] = amp * libm.sin(0.5 * t[sine]) + amp
    out[last] = -amp
    return out


@dataclass(frozen=True)
class PaperDisturbance:
    """SPEC §4 / the paper's profile (intervals half-open except Z's ramp on the closed [0, 40]).

    * X, Y: 0.5 on [10, 20), 0.5 sin(0.5t) + 0.5 on [20, 30), -0.5 on [30, 40), 0 elsewhere.
    * Z: -2 + 0.02 t on [0, 40], 0 elsewhere.
    * phi, theta, psi: 0.2 on [0, 20), 0.2 sin(0.5t) + 0.2 on [20, 30), -0.2 on [30, 40), 0 elsewhere.
    """

    def __call__(self, t) -> np.ndarray:
        t = _times(t)
        xy = _piecewise_step_sine_step(t, 0.5, 10.0)
        att = _piecewise_step_sine_step(t, 0.2, 0.0)
        z = np.where((t >= 0.0) & (t <= 40.0), -2.0 + 0.02 * t, 0.0)
        return np.column_stack([xy, xy.copy(), z, att, att.copy(), att.copy()])


@dataclass(frozen=True)
class NoDisturbance:
    """All six disturbance accelerations zero."""

    def __call__(self, t) -> np.ndarray:
        return np.zeros((_times(t).size, 6))


@dataclass(frozen=True)
class Gust:
    """One "1 - cosine" gust on one channel: ``amp/2 (1 - cos(2 pi (t - t0)/T))`` on [t0, t0 + T)."""

    channel: int
    t0: float
    duration: float
    amplitude: float

    def evaluate(self, t: np.ndarray) -> np.ndarray:
        """The gust's contribution on the grid ``t`` (zero outside [t0, t0 + duration))."""
        out = np.zeros_like(t)
        inside = (t >= self.t0) & (t < self.t0 + self.duration)
        phase = 2.0 * math.pi * (t[inside] - self.t0) / self.duration
        out[inside] = 0.5 * self.amplitude * (1.0 - libm.cos(phase))
        return out


def _default_gusts() -> tuple[Gust, ...]:
    """A deterministic set of 1-cosine gusts on every channel (translational ones are larger)."""
    return (
        Gust(0, 3.0, 2.0, 1.0),
        Gust(1, 6.0, 3.0, -0.8),
        Gust(2, 9.0, 2.0, -1.5),
        Gust(0, 14.0, 1.0, -1.2),
        Gust(1, 14.5, 1.5, 1.2),
        Gust(3, 4.0, 1.0, 0.3),
        Gust(4, 11.0, 1.5, -0.3),
        Gust(5, 17.0, 2.0, 0.2),
    )


@dataclass(frozen=True)
class Gusts:
    """A sum of deterministic 1-cosine gusts."""

    gusts: tuple[Gust, ...] = field(default_factory=_default_gusts)

    def __call__(self, t) -> np.ndarray:
        t = _times(t)
        out = np.zeros((t.size, 6))
        for gust in self.gusts:
            out[:, gust.channel] += gust.evaluate(t)
        return out
