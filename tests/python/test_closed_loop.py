"""Closed loop through the real FMUs with fmpy (skipped when target/fmu is not built).

The 40 s paper runs (40 000 steps at h = 1 ms) are made once per controller per module by the
``paper_runs`` fixture and shared by the tests below.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np
import pytest

from quadfmu import CoSimulation, FmuError, ParamChange, RunConfig, RunResult, run
from quadfmu.metrics import compute_metrics, eso_mask, tracking_error
from quadfmu.names import CHANNELS, CONTROLLER_LABELS, ESO_DIST, TRUE_LUMPED
from quadfmu.quadsim import compare, run_quadsim

H = 1e-3
STOP = 40.0
K_CHANGE = 20000  # t = 20 s

#: |eso.<c>.dist - D_<c>| bound (m/s² for x, y, z; rad/s² for the angles) for CGNFTSMC on the
#: paper scenario, on t >= 2 s excluding [T, T + 0.5 s) after each disturbance jump T = 10, 20, 30
#: (0.5 s is 10 time constants of the slowest ESO, psi with omega_o = 20).
#: A linear ESO lags a ramping disturbance by 3·|dD/dt|/omega_o: during the sine on [20, 30)
#: x, y: 3·0.25/25 = 0.030 (measured 0.0305), phi, theta: 3·0.1/50 = 0.006 (measured 0.020, the
#: tail of the start-up transient at t ≈ 2.2 s), psi: 3·0.1/20 = 0.015 (0.0150), z: ramp 0.02/s,
#: 3·0.02/25 = 0.0024 (0.0027). The bounds add a margin to these.
ESO_BOUNDS = {"x": 0.04, "y": 0.04, "z": 0.005, "phi": 0.03, "theta": 0.03, "psi": 0.02}

RunCache = Callable[[int], RunResult]


def assert_identical(a: RunResult, b: RunResult, rows: slice = slice(None)) -> None:
    """Bit-identical logs on ``rows``; on failure name the first differing row and column."""
    x, y = a.data[rows], b.data[rows]
    assert x.shape == y.shape, f"shapes differ: {x.shape} vs {y.shape}"
    differ = ~((x == y) | (np.isnan(x) & np.isnan(y)))
    if differ.any():
        row, col = map(int, np.argwhere(differ)[0])
        pytest.fail(f"logs differ first at t = {x[row, 0]:.6f} s in column {a.columns[col]!r}: "
                    f"{x[row, col]!r} vs {y[row, col]!r} ({int(differ.any(axis=1).sum())} rows differ)")


@pytest.fixture(scope="module")
def paper_runs(fmu_dir: Path) -> RunCache:
    """controller -> its 40 s paper run (made on first request, once per module)."""
    cache: dict[int, RunResult] = {}

    def get(controller: int) -> RunResult:
        if controller not in cache:
            cache[controller] = run(RunConfig(fmu_dir=fmu_dir, controller=controller, step=H, stop=STOP))
        return cache[controller]

    return get


@pytest.mark.parametrize("controller", [1, 2, 3, 4], ids=lambda c: CONTROLLER_LABELS[c])
def test_paper_runs_stay_bounded(paper_runs: RunCache, controller: int) -> None:
    result = paper_runs(controller)
    assert len(result) == 40000
    assert np.array_equal(result.t, np.arange(40000) * H)  # t_k = k*h exactly
    assert np.all(np.isfinite(result.data)), "non-finite value in the log"
    err = np.abs(tracking_error(result))
    assert np.max(err) < 5.0, f"position error reached {np.max(err):.3g} m"


def test_cgnftsmc_rms_after_transient(paper_runs: RunCache) -> None:
    rms = compute_metrics(paper_runs(1))["rms"]
    assert rms["window"] == [10.0, STOP]
    for axis in "xyz":
        assert rms[axis] <= 0.02, f"RMS e_{axis} over [10, 40] = {rms[axis]:.4g} m > 0.02 m"


@pytest.mark.parametrize("controller", [1, 2, 3, 4], ids=lambda c: CONTROLLER_LABELS[c])
def test_fmpy_loop_equals_pure_rust_loop(
    paper_runs: RunCache, quadsim_binary: Path, tmp_path: Path, controller: int
) -> None:
    rust = run_quadsim(controller, H, STOP, tmp_path / "quadsim.csv", binary=quadsim_binary)
    result = paper_runs(controller)
    assert len(rust["t"]) >= len(result), "quadsim wrote fewer rows than the fmpy loop"
    cmp = compare(result, rust)
    assert cmp.max_abs_overall <= 1e-9, (
        f"max |fmpy - quadsim| / max(1, |quadsim|) = {cmp.max_abs_overall:.3g} "
        f"({cmp.worst_column} at t = {cmp.worst_row * H:.3f} s)"
    )


def test_eso_tracks_true_lumped_disturbance(paper_runs: RunCache) -> None:
    result = paper_runs(1)
    mask = eso_mask(result.t, start=2.0, jumps=(10.0, 20.0, 30.0), window=0.5)
    err = np.abs(result.cols(ESO_DIST) - result.cols(TRUE_LUMPED))[mask]
    worst = {c: float(np.max(err[:, i])) for i, c in enumerate(CHANNELS)}
    for c in CHANNELS:
        assert worst[c] <= ESO_BOUNDS[c], f"ESO {c}: max error {worst[c]:.4g} > {ESO_BOUNDS[c]}"


@pytest.mark.parametrize("controller", [1, 3], ids=lambda c: CONTROLLER_LABELS[c])
def test_observer_based_controllers_need_no_velocity_input(
    paper_runs: RunCache, fmu_dir: Path, controller: int
) -> None:
    """CGNFTSMC (and PD+ESO) with every velocity input held at 0: the identical trajectory."""
    sensorless = run(RunConfig(fmu_dir=fmu_dir, controller=controller, step=H, stop=STOP,
                               zero_velocity=True))
    assert_identical(sensorless, paper_runs(controller))


def test_zero_velocity_option_reaches_the_controller(fmu_dir: Path) -> None:
    """NFTSMC reads the rates, so zeroing them must change its run (the option is not a no-op)."""
    normal = run(RunConfig(fmu_dir=fmu_dir, controller=2, step=H, stop=2.0))
    zeroed = run(RunConfig(fmu_dir=fmu_dir, controller=2, step=H, stop=2.0, zero_velocity=True))
    assert not np.array_equal(normal.data, zeroed.data)


def test_gain_change_mid_run(paper_runs: RunCache, fmu_dir: Path) -> None:
    base = paper_runs(1)
    changed = run(RunConfig(fmu_dir=fmu_dir, step=H, stop=25.0,
                            changes=(ParamChange(20.0, "x.k1", 2.0),)))
    assert changed.events == [{"t": 20.0, "name": "controller.x.k1", "value": 2.0, "accepted": True}]
    assert_identical(changed, base, slice(0, K_CHANGE))  # before the change: identical
    after = slice(K_CHANGE, len(changed))
    assert not np.array_equal(changed.data[after], base.data[after])  # after: differs
    assert not np.array_equal(changed.col("x")[after], base.col("x")[after])


def test_invalid_gain_is_refused_and_run_goes_on(paper_runs: RunCache, fmu_dir: Path) -> None:
    base = paper_runs(1)
    config = RunConfig(fmu_dir=fmu_dir, step=H, stop=25.0)
    with CoSimulation(config) as sim:
        sim.advance_until(20.0)
        with pytest.raises(FmuError) as info:
            sim.set_variable("x.k1", -1.0)
        sim.run_to_end()
        refused = sim.result()
    err = info.value
    assert err.status == 2, f"expected Discard, got status {err.status}"
    assert err.log_message and "x.k1" in err.log_message, f"logged message: {err.log_message!r}"
    assert_identical(refused, base, slice(0, len(refused)))


def test_refused_change_is_recorded_by_the_hook(paper_runs: RunCache, fmu_dir: Path) -> None:
    refused = run(RunConfig(fmu_dir=fmu_dir, step=H, stop=21.0,
                            changes=(ParamChange(20.0, "x.k1", -1.0, on_refused="continue"),)))
    (event,) = refused.events
    assert event["accepted"] is False and "x.k1" in event["message"]
    assert_identical(refused, paper_runs(1), slice(0, len(refused)))


def test_fmu_state_restore_is_bit_identical(fmu_dir: Path) -> None:
    with CoSimulation(RunConfig(fmu_dir=fmu_dir, step=H, stop=STOP)) as sim:
        sim.advance_until(20.0)
        state = sim.get_state()
        sim.advance_until(30.0)
        first_log = np.hstack([sim.plant_log[20000:30000], sim.controller_log[20000:30000]])
        first_end = sim.plant_outputs()
        sim.set_state(state)
        assert sim.k == 20000
        sim.advance_until(30.0)
        second_log = np.hstack([sim.plant_log[20000:30000], sim.controller_log[20000:30000]])
        assert np.array_equal(first_log, second_log)
        assert np.array_equal(first_end, sim.plant_outputs())
        sim.free_state(state)


@pytest.mark.parametrize("scenario", ["hover", "step", "figure8", "gusts"])
def test_other_scenarios_run(fmu_dir: Path, tmp_path: Path, scenario: str) -> None:
    result = run(RunConfig(fmu_dir=fmu_dir, scenario=scenario, stop=5.0))
    metrics = compute_metrics(result)
    assert metrics["finite"] and max(metrics["max_abs_error"].values()) < 5.0
