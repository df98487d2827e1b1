"""Element-wise sin/cos with the bits of the Rust side's ``libm`` crate (fdlibm/musl algorithm).

Why not ``math.sin`` / ``numpy.sin``: the pure-Rust loop (quadsim) and the FMUs' scenario code use
the ``libm`` crate, a port of musl/FreeBSD fdlibm. glibc's ``sin`` (behind Python's ``math``) and
numpy's SIMD kernels are as accurate but round differently in the last ulp for a few percent of
the arguments (on the paper's grid t_k = k·1e-3: 2457 of 40 001 points differ from the crate).
The sliding-mode attitude loops amplify such 1-ulp reference differences to visible differences
within seconds, so the fmpy loop can only equal the Rust loop if both see the same reference bits.

This module therefore reimplements fdlibm's ``__sin``, ``__cos`` and the ``__rem_pio2`` paths for
``|x| < 2^20·π/2`` in plain IEEE double arithmetic (which Python floats are), following
``libm-0.2.16/src/math/{sin,cos,k_sin,k_cos,rem_pio2}.rs`` line by line. Larger arguments (never
used by the scenarios here) fall back to ``math``.
"""

from __future__ import annotations

import math
import struct

import numpy as np

_S1 = -1.66666666666666324348e-01
_S2 = 8.33333333332248946124e-03
_S3 = -1.98412698298579493134e-04
_S4 = 2.75573137070700676789e-06
_S5 = -2.50507602534068634195e-08
_S6 = 1.58969099521155010221e-10

_C1 = 4.16666666666666019037e-02
_C2 = -1.38888888888741095749e-03
_C3 = 2.48015872894767294178e-05
_C4 = -2.75573143513906633035e-07
_C5 = 2.08757232129817482790e-09
_C6 = -1.13596475577881948265e-11

_TO_INT = 1.5 / 2.2204460492503131e-16
_INV_PIO2 = 6.36619772367581382433e-01
_PIO2_1 = 1.57079632673412561417e00
_PIO2_1T = 6.07710050650619224932e-11
_PIO2_2 = 6.07710050630396597660e-11
_PIO2_2T = 2.02226624879595063154e-21
_PIO2_3 = 2.02226624871116645580e-21
_PIO2_3T = 8.47842766036889956997e-32


def _bits(x: float) -> int:
    """The 64 bits of a double."""
    return struct.unpack("<Q", struct.pack("<d", x))[0]


def _high(x: float) -> int:
    """|high word| of a double (sign bit cleared)."""
    return (_bits(x) >> 32) & 0x7FFFFFFF


def _k_sin(x: float, y: float, iy: int) -> float:
    """fdlibm __sin on [-π/4, π/4]; y is the tail of x."""
    z = x * x
    w = z * z
    r = _S2 + z * (_S3 + z * _S4) + z * w * (_S5 + z * _S6)
    v = z * x
    if iy == 0:
        return x + v * (_S1 + z * r)
    return x - ((z * (0.5 * y - v * r) - y) - v * _S1)


def _k_cos(x: float, y: float) -> float:
    """fdlibm __cos on [-π/4, π/4]; y is the tail of x."""
    z = x * x
    w = z * z
    r = z * (_C1 + z * (_C2 + z * _C3)) + w * w * (_C4 + z * (_C5 + z * _C6))
    hz = 0.5 * z
    w = 1.0 - hz
    return w + (((1.0 - w) - hz) + (z * r - x * y))


def _medium(x: float, ix: int) -> tuple[int, float, float]:
    """Cody-Waite reduction x = n·π/2 + (y0 + y1), up to three rounds."""
    f_n = (x * _INV_PIO2 + _TO_INT) - _TO_INT
    n = int(f_n)
    r = x - f_n * _PIO2_1
    w = f_n * _PIO2_1T
    y0 = r - w
    ex = ix >> 20
    if ex - ((_bits(y0) >> 52) & 0x7FF) > 16:
        t = r
        w = f_n * _PIO2_2
        r = t - w
        w = f_n * _PIO2_2T - ((t - r) - w)
        y0 = r - w
        if ex - ((_bits(y0) >> 52) & 0x7FF) > 49:
            t = r
            w = f_n * _PIO2_3
            r = t - w
            w = f_n * _PIO2_3T - ((t - r) - w)
            y0 = r - w
    return n, y0, (r - y0) - w


def _small_multiple(x: float, k: int) -> tuple[int, float, float]:
    """Reduction by k·π/2 for 1 <= |k| <= 4 (fdlibm's unrolled cases)."""
    if x >= 0:
        z = x - k * _PIO2_1
        y0 = z - k * _PIO2_1T
        return k, y0, (z - y0) - k * _PIO2_1T
    z = x + k * _PIO2_1
    y0 = z + k * _PIO2_1T
    return -k, y0, (z - y0) + k * _PIO2_1T


def _rem_pio2(x: float, ix: int) -> tuple[int, float, float]:
    """fdlibm __rem_pio2 for |x| < 2^20·π/2 (caller guarantees the range)."""
    if ix <= 0x400F6A7A:  # |x| ~<= 5π/4
        if (ix & 0xFFFFF) == 0x921FB:
            return _medium(x, ix)
        return _small_multiple(x, 1 if ix <= 0x4002D97C else 2)
    if ix <= 0x401C463B:  # |x| ~<= 9π/4
        if ix <= 0x4015FDBC:
            return _medium(x, ix) if ix == 0x4012D97C else _small_multiple(x, 3)
        return _medium(x, ix) if ix == 0x401921FB else _small_multiple(x, 4)
    return _medium(x, ix)


def sin_scalar(x: float) -> float:
    """sin(x) with the libm crate's bits."""
    ix = _high(x)
    if ix <= 0x3FE921FB:
        return x if ix < 0x3E500000 else _k_sin(x, 0.0, 0)
    if ix >= 0x413921FB:
        return math.sin(x)  # NaN/Inf or huge: outside the ported range
    n, y0, y1 = _rem_pio2(x, ix)
    return (_k_sin(y0, y1, 1), _k_cos(y0, y1), -_k_sin(y0, y1, 1), -_k_cos(y0, y1))[n & 3]


def cos_scalar(x: float) -> float:
    """cos(x) with the libm crate's bits."""
    ix = _high(x)
    if ix <= 0x3FE921FB:
        return 1.0 if ix < 0x3E46A09E else _k_cos(x, 0.0)
    if ix >= 0x413921FB:
        return math.cos(x)
    n, y0, y1 = _rem_pio2(x, ix)
    return (_k_cos(y0, y1), -_k_sin(y0, y1, 1), -_k_cos(y0, y1), _k_sin(y0, y1, 1))[n & 3]


def _apply(func, t: np.ndarray) -> np.ndarray:
    """Apply a scalar function to every element of a float array."""
    flat = np.asarray(t, dtype=float).ravel()
    return np.fromiter(map(func, flat.tolist()), dtype=float, count=flat.size).reshape(np.shape(t))


def sin(t: np.ndarray) -> np.ndarray:
    """Element-wise :func:`sin_scalar`."""
    return _apply(sin_scalar, t)


def cos(t: np.ndarray) -> np.ndarray:
    """Element-wise :func:`cos_scalar`."""
    return _apply(cos_scalar, t)
