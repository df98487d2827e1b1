"""Element-wise sin/cos through the C library's libm (Python's ``math``).

numpy may use its own SIMD implementations of sin/cos that differ from glibc in the last ulp. The
Rust side calls libm, so references and disturbances are evaluated through ``math`` to give the
same bits to both closed loops (the cross-check compares them at 1e-9; this keeps it honest).
"""

from __future__ import annotations

import math

import numpy as np


def _apply(func, t: np.ndarray) -> np.ndarray:
    """Apply a scalar ``math`` function to every element of a 1-D float array."""
    flat = np.asarray(t, dtype=float).ravel()
    return np.fromiter(map(func, flat.tolist()), dtype=float, count=flat.size).reshape(np.shape(t))


def sin(t: np.ndarray) -> np.ndarray:
    """libm ``sin`` element-wise."""
    return _apply(math.sin, t)


def cos(t: np.ndarray) -> np.ndarray:
    """libm ``cos`` element-wise."""
    return _apply(math.cos, t)
