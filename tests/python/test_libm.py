"""The fdlibm port gives the Rust ``libm`` crate's bits (vectors produced with libm 0.2.16)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from quadfmu import libm

# (x, sin x, cos x) as printed by the libm crate (float.hex); the first eight are points of the
# paper grid 0.5·k·1e-3 (k = 234, 480, ...) where glibc's sin or cos differ by one ulp.
VECTORS = [
    (0.5 * (234 * 1e-3), "0x1.de23ae6d763c7p-4", "0x1.fc7fe68f1fe7bp-1"),
    (0.5 * (480 * 1e-3), "0x1.e6d0a2756c3bcp-3", "0x1.f1533606b4659p-1"),
    (0.5 * (738 * 1e-3), "0x1.7156dd4aa80adp-2", "0x1.dd8958ad29fd1p-1"),
    (0.5 * (815 * 1e-3), "0x1.95d3ac67c1c00p-2", "0x1.d61319db6a499p-1"),
    (0.5 * (920 * 1e-3), "0x1.c69a552226ee0p-2", "0x1.cac76498be14cp-1"),
    (0.5 * (1039 * 1e-3), "0x1.fc5c623f8f924p-2", "0x1.bc735847274dcp-1"),
    (0.5 * (1074 * 1e-3), "0x1.05eb43e2abe8cp-1", "0x1.b7ef40a9330a3p-1"),
    (0.5 * (1130 * 1e-3), "0x1.122205970ef17p-1", "0x1.b06deac2c911cp-1"),
    (12.5, "-0x1.0fa78cc21cfbbp-4", "0x1.fedf6a8227774p-1"),
    (0.5 * (33333 * 1e-3), "-0x1.a2fef706d464cp-1", "-0x1.2641725883aedp-1"),
    (0.5 * (39999 * 1e-3), "0x1.d352cd0685f9ep-1", "0x1.a257e9859ac6ap-2"),
    (-3.0, "-0x1.210386db6d55bp-3", "-0x1.fae04be85e5d2p-1"),
    (float.fromhex("0x1.12e0be826d695p-30"), "0x1.12e0be826d695p-30", "0x1.0000000000000p+0"),
    (4 * 1.5707963267948966, "-0x1.1a62633145c07p-52", "0x1.0000000000000p+0"),
]


@pytest.mark.parametrize(("x", "s", "c"), VECTORS)
def test_bits_of_the_libm_crate(x: float, s: str, c: str) -> None:
    assert libm.sin_scalar(x) == float.fromhex(s)
    assert libm.cos_scalar(x) == float.fromhex(c)


def test_close_to_math_everywhere() -> None:
    x = np.random.default_rng(3).uniform(-100, 100, 5000)
    np.testing.assert_allclose(libm.sin(x), np.sin(x), rtol=0, atol=4e-16)
    np.testing.assert_allclose(libm.cos(x), np.cos(x), rtol=0, atol=4e-16)
    assert libm.sin_scalar(0.0) == 0.0 and libm.cos_scalar(0.0) == 1.0
    assert math.isnan(libm.sin_scalar(math.nan)) and libm.sin_scalar(1e300) == math.sin(1e300)
