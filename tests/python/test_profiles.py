"""Reference generators, disturbance profiles and scenarios (no FMU needed)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from quadfmu import libm
from quadfmu.disturbances import Gust, Gusts, NoDisturbance, PaperDisturbance
from quadfmu.references import FigureEight, Helix, Hover, Step
from quadfmu.scenarios import SCENARIOS, get_scenario


def test_helix_matches_paper() -> None:
    t = np.array([0.0, 1.0, math.pi, 40.0])
    ref = Helix()(t)
    assert ref.shape == (4, 4)
    np.testing.assert_allclose(ref[:, 0], np.cos(0.5 * t), rtol=0, atol=1e-15)
    np.testing.assert_allclose(ref[:, 1], np.sin(0.5 * t), rtol=0, atol=1e-15)
    np.testing.assert_allclose(ref[:, 2], 0.2 * t + 2.0, rtol=0, atol=1e-15)
    assert np.all(ref[:, 3] == float.fromhex("0x1.0c152382d7366p+0"))  # pi/3 correctly rounded
    assert ref[0, 0] == 1.0 and ref[0, 1] == 0.0 and ref[0, 2] == 2.0


def test_helix_uses_the_libm_port() -> None:
    t = np.arange(1000) * 1e-3
    ref = Helix()(t)
    assert all(ref[k, 0] == libm.cos_scalar(0.5 * t[k]) for k in range(1000))
    assert all(ref[k, 1] == libm.sin_scalar(0.5 * t[k]) for k in range(1000))


def test_hover_and_step() -> None:
    t = np.array([0.0, 0.999, 1.0, 5.0])
    assert np.array_equal(Hover()(t), np.tile([0.0, 0.0, 1.0, 0.0], (4, 1)))
    step = Step()(t)
    assert np.array_equal(step[:, :3], [[0, 0, 0], [0, 0, 0], [1, 1, 1], [1, 1, 1]])  # t >= 1: on


def test_figure_eight_is_a_lemniscate() -> None:
    t = np.linspace(0, 4 * math.pi, 101)  # one period at omega = 0.5
    ref = FigureEight()(t)
    x, y = ref[:, 0], ref[:, 1]
    np.testing.assert_allclose(y, x * np.cos(0.5 * t), atol=1e-12)  # Gerono: y = x cos(wt)
    assert ref[0, 0] == 0.0 and ref[0, 1] == 0.0
    assert np.all(ref[:, 2] == 1.0)


@pytest.mark.parametrize(
    ("t", "xy", "z", "att"),
    [
        (-1.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, -2.0, 0.2),  # Z ramp and attitude steps start at t = 0 (closed)
        (9.999, 0.0, -2.0 + 0.02 * 9.999, 0.2),
        (10.0, 0.5, -1.8, 0.2),  # X/Y step on [10, 20)
        (19.999, 0.5, -2.0 + 0.02 * 19.999, 0.2),
        (20.0, 0.5 * math.sin(10.0) + 0.5, -1.6, 0.2 * math.sin(10.0) + 0.2),  # sine on [20, 30)
        (29.999, 0.5 * math.sin(0.5 * 29.999) + 0.5, -2 + 0.02 * 29.999,
         0.2 * math.sin(0.5 * 29.999) + 0.2),
        (30.0, -0.5, -1.4, -0.2),  # negative step on [30, 40)
        (39.999, -0.5, -2 + 0.02 * 39.999, -0.2),
        (40.0, 0.0, -1.2, 0.0),  # Z is closed at 40, the others are open
        (40.001, 0.0, 0.0, 0.0),
    ],
)
def test_paper_disturbance_boundaries(t: float, xy: float, z: float, att: float) -> None:
    d = PaperDisturbance()(np.array([t]))[0]
    assert d[0] == pytest.approx(xy, abs=1e-15) and d[1] == d[0]
    assert d[2] == pytest.approx(z, abs=1e-14)
    assert d[3] == pytest.approx(att, abs=1e-15) and d[4] == d[3] and d[5] == d[3]


def test_paper_disturbance_on_grid_is_piecewise() -> None:
    t = np.arange(40001) * 1e-3
    d = PaperDisturbance()(t)
    assert d.shape == (40001, 6)
    assert np.all(d[t < 10, 0] == 0) and np.all(d[(t >= 10) & (t < 20), 0] == 0.5)
    assert np.all(d[(t >= 30) & (t < 40), 0] == -0.5) and d[-1, 0] == 0.0


def test_no_disturbance() -> None:
    assert np.array_equal(NoDisturbance()(np.arange(5.0)), np.zeros((5, 6)))


def test_one_minus_cosine_gust() -> None:
    gust = Gust(channel=2, t0=1.0, duration=2.0, amplitude=-1.5)
    t = np.array([0.999, 1.0, 1.5, 2.0, 2.999, 3.0])
    values = gust.evaluate(t)
    assert values[0] == 0 and values[1] == 0 and values[-1] == 0
    assert values[3] == pytest.approx(-1.5)  # peak at mid-gust
    assert values[2] == pytest.approx(-0.75)
    total = Gusts((gust,))(t)
    assert np.array_equal(total[:, 2], values) and np.all(total[:, [0, 1, 3, 4, 5]] == 0)


def test_default_gusts_are_deterministic_and_bounded() -> None:
    t = np.arange(0, 20, 1e-2)
    a, b = Gusts()(t), Gusts()(t)
    assert np.array_equal(a, b) and np.max(np.abs(a)) <= 1.5 + 1e-12 and np.any(a != 0)


def test_scenarios() -> None:
    assert set(SCENARIOS) == {"paper", "hover", "step", "figure8", "gusts"}
    paper = get_scenario("paper")
    assert paper.stop == 40.0 and isinstance(paper.reference, Helix)
    assert isinstance(paper.disturbance, PaperDisturbance)
    with pytest.raises(ValueError, match="unknown scenario"):
        get_scenario("nope")
