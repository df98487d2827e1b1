"""The plant as model exchange (QuadrotorPlant.fmu's <ModelExchange>, the CS plant's binary) under
CVODE against the co-simulation plant's fixed-sub-step RK4 (h = max_substep = 1 ms).

Open loop, fmpy's own simulate_fmu: a 10 s hover-and-step in thrust/torque mode stays within
1e-6 m of the RK4 plant, and so does a rotor-speed step through the motor lag. Closed loop, the
paper scenario under the master of tests/python/me_master.py: the ME plant integrated between
controller samples flies the CS plant's trajectory. Each test runs on the FMI 2.0 FMUs and on the
FMI 3.0 ones (target/fmu/fmi3), the latter skipped while its plant declares no <ModelExchange>.

An input step is a table with two rows at the step time: fmpy's ME loop stops CVODE there, applies
the right-hand value in event mode and re-initialises CVODE; its CS loop applies the right-hand
value at the communication point, so the CS plant steps from t = T with the new input too.
"""

from __future__ import annotations

from pathlib import Path

import fmpy
import numpy as np
import pytest

from me_master import has_model_exchange, paper_loop  # tests/python/me_master.py
from quadfmu.names import PLANT_FMU, PLANT_INPUTS, POSE

STOP = 10.0
H = 1e-3  # the CS plant's communication step = its RK4 sub-step (max_substep's default)
RTOL = 1e-10  # CVODE's relative tolerance (fmpy: absolute tolerance = rtol * nominal)
ME_OUTPUT = 1e-2  # the ME run's output interval: every 10th CS point is compared

#: The issue's goal: the ME plant under CVODE within 1e-6 m of the RK4 plant over 10 s (measured
#: 6.0e-9 m in thrust/torque mode, 7.9e-9 m in rotor-speed mode; 2.1e-7 and 2.4e-7 m at rtol
#: 1e-8, 1.4e-10 and 1.1e-10 m at rtol 1e-12: the difference is CVODE's error, not the RK4's).
POSITION_TOL = 1e-6
#: |rotor_1 ME - CS| bound in the rotor-speed run, rad/s (measured 2.4e-6 rad/s at rtol 1e-10,
#: of 822 rad/s: CVODE's absolute tolerance on it is rtol * nominal = 1e-10, nominal 1).
ROTOR_TOL = 1e-5


@pytest.fixture(params=["fmi2", "fmi3"])
def fmi_dir(request, fmu_dir: Path) -> Path:
    """The folder of the FMI 2.0 (target/fmu) or FMI 3.0 (target/fmu/fmi3) FMUs; the FMI 3.0
    case is skipped while its plant declares no <ModelExchange> (it is to come)."""
    folder = fmu_dir if request.param == "fmi2" else fmu_dir / "fmi3"
    plant = folder / f"{PLANT_FMU}.fmu"
    if not plant.is_file():
        pytest.fail(f"{plant} absent: run ./build-fmu")
    if not has_model_exchange(plant):
        if request.param == "fmi3":
            pytest.skip(f"{plant} declares no <ModelExchange> yet (the FMI 3.0 ME plant is to come)")
        pytest.fail(f"{plant} declares no <ModelExchange>")
    return folder


def _starts(plant: Path) -> dict[str, float]:
    """The plant's start values, by name."""
    md = fmpy.read_model_description(str(plant))
    return {v.name: float(v.start) for v in md.modelVariables if v.start is not None}


def input_table(defaults: dict[str, float], steps: list[tuple[float, dict[str, float]]]) -> np.ndarray:
    """fmpy's input signal: every plant input at ``defaults`` (its start values) from t = 0, then
    at each (T, changes) of ``steps`` a jump (two rows at T, left and right values), held to STOP."""
    names = list(PLANT_INPUTS)
    value = {n: defaults[n] for n in names}
    rows = [(0.0, *value.values())]
    for t, changes in steps:
        rows.append((t, *value.values()))
        value.update(changes)
        rows.append((t, *value.values()))
    rows.append((STOP, *value.values()))
    return np.array(rows, dtype=[("time", np.float64)] + [(n, np.float64) for n in names])


def me_and_cs(plant: Path, signals: np.ndarray, start_values: dict) -> tuple[np.ndarray, np.ndarray]:
    """(ME, CS) runs of ``plant`` to STOP on the same inputs, the CS one sampled at the ME
    output times (t = j*ME_OUTPUT); columns POSE and the attitude rates."""
    out = list(POSE) + ["phi_dot", "theta_dot", "psi_dot", "rotor_1"]
    me = fmpy.simulate_fmu(str(plant), fmi_type="ModelExchange", solver="CVode",
                           relative_tolerance=RTOL, output_interval=ME_OUTPUT, stop_time=STOP,
                           start_values=start_values, input=signals, output=out)
    cs = fmpy.simulate_fmu(str(plant), fmi_type="CoSimulation", step_size=H, output_interval=H,
                           stop_time=STOP, start_values=start_values, input=signals, output=out)
    # The ME result may record event times twice; keep the output grid points.
    grid = np.arange(round(STOP / ME_OUTPUT) + 1) * ME_OUTPUT
    at_me = np.array([np.flatnonzero(np.isclose(me["time"], t, rtol=0, atol=1e-9))[-1] for t in grid])
    at_cs = np.array([np.flatnonzero(np.isclose(cs["time"], t, rtol=0, atol=1e-9))[0] for t in grid])
    me, cs = me[at_me], cs[at_cs]
    assert np.allclose(me["time"], cs["time"], rtol=0, atol=1e-9)
    return (np.column_stack([me[n] for n in out]), np.column_stack([cs[n] for n in out]))


def _position_error(me: np.ndarray, cs: np.ndarray) -> float:
    return float(np.abs(me[:, :3] - cs[:, :3]).max())


def test_me_plant_hovers_and_steps_as_the_rk4_plant(fmi_dir):
    """Thrust/torque mode: hover at m*g to t = 5 s, then +10 % thrust, then at t = 6.5 s a small
    roll and pitch torque. The ME plant under CVODE (rtol 1e-10) keeps within POSITION_TOL of the
    CS plant's RK4 at every 10 ms point; both hover exactly before the step, and the vehicle
    climbs by metres and drifts sideways by centimetres after it (a plant frozen at its start, or
    ME outputs that ignored the inputs, would be far off)."""
    plant = fmi_dir / f"{PLANT_FMU}.fmu"
    starts = _starts(plant)
    weight = starts["m"] * starts["g"]
    signals = input_table({**starts, "thrust": weight},
                          [(5.0, {"thrust": 1.1 * weight}), (6.5, {"tau_x": 2e-3, "tau_y": -1e-3})])
    me, cs = me_and_cs(plant, signals, {})
    t = np.arange(me.shape[0]) * ME_OUTPUT
    err = _position_error(me, cs)
    assert err <= POSITION_TOL, f"max |position difference| {err:.3g} m"
    before = t <= 5.0
    assert np.abs(me[before, :6]).max() < 1e-9 and np.abs(cs[before, :6]).max() < 1e-9
    assert me[-1, 2] > 5.0  # climbed: about 0.5 * (0.1 g) * (5 s)^2
    assert np.hypot(me[-1, 0], me[-1, 1]) > 0.01 and np.abs(me[-1, 3:5]).min() > 1e-3


def test_me_plant_follows_a_rotor_speed_step_through_the_motor_lag(fmi_dir):
    """Rotor-speed mode with a 20 ms motor lag (input_mode 2, motor_tau 0.02): the rotors start
    at the hover speed; at t = 5 s all four are commanded to sqrt(1.1) times it (+10 % thrust)
    and rotor 1 0.5 rad/s more (a small torque about every axis). The CS plant solves the lag
    exactly and its RK4 stages use the exact rotor speeds; the ME plant gives CVODE the lag's
    derivative. Positions agree within POSITION_TOL, the rotor speed within ROTOR_TOL; the
    rotors reached the command, the vehicle climbed and the differential speed turned it."""
    plant = fmi_dir / f"{PLANT_FMU}.fmu"
    starts = _starts(plant)
    hover = starts["omega_1"]
    fast = hover * np.sqrt(1.1)
    signals = input_table(starts, [(5.0, {"omega_1": fast + 0.5, "omega_2": fast,
                                          "omega_3": fast, "omega_4": fast})])
    me, cs = me_and_cs(plant, signals, {"input_mode": 2, "motor_tau": 0.02})
    err = _position_error(me, cs)
    assert err <= POSITION_TOL, f"max |position difference| {err:.3g} m"
    rotor_err = float(np.abs(me[:, -1] - cs[:, -1]).max())
    assert rotor_err <= ROTOR_TOL, f"max |rotor_1 difference| {rotor_err:.3g} rad/s"
    assert abs(me[-1, -1] - (fast + 0.5)) < 1e-6 and me[-1, 2] > 5.0
    assert np.abs(me[-1, 3:6]).min() > 1e-3  # the differential speed tilted and turned it


LOOP_STOP = 4.0  # s of the paper scenario: the helix is caught by t = 3.5 s
LOOP_RTOL = 1e-10  # CVODE's relative tolerance in the loop
#: |ME-loop position - CS-loop position| bound over the run, m: measured 1.3e-7 m (at t = 0.38 s,
#: in the first climb), 1.0e-5 m at rtol 1e-8, 1.4e-9 m at rtol 1e-12 (CVODE's error again; the
#: sliding-mode law passes it on: its torques differ by up to 3e-3 N.m at rtol 1e-10).
LOOP_TOL = 1e-6
#: Tracking: the loop starts 2.24 m off the helix and is within this of it on [3.5 s, 4 s), m
#: (measured 0.0069 m, ME and CS plant alike).
TRACK_TOL = 0.02


@pytest.fixture(scope="module")
def cs_loops(fmu_dir: Path):
    """folder -> the paper loop under tests/python/me_master.py with the CS plant (made once)."""
    cache: dict[Path, dict] = {}

    def get(folder: Path) -> dict:
        if folder not in cache:
            cache[folder] = paper_loop(folder, LOOP_STOP, H, plant="cs")
        return cache[folder]

    return get


def test_the_master_with_the_cs_plant_is_the_package_loop(fmu_dir, cs_loops):
    """The master of me_master.py, plant as CS, logs the pose, rates and reference of
    quadfmu's fmpy loop (RunConfig defaults: CGNFTSMC, paper scenario) bit for bit: its wiring
    and exchange order are the package's, so the ME comparison below is of the plant alone."""
    from quadfmu import RunConfig, run
    from quadfmu.names import PLANT_OUTPUTS, REFERENCE

    mine = cs_loops(fmu_dir)
    ref = run(RunConfig(fmu_dir=fmu_dir, stop=LOOP_STOP, step=H))
    cols = [ref.columns.index(c) for c in PLANT_OUTPUTS]
    assert mine["plant"].tobytes() == ref.data[:, cols].tobytes()
    cols = [ref.columns.index(c) for c in REFERENCE]
    assert mine["reference"].tobytes() == ref.data[:, cols].tobytes()


def test_the_paper_loop_with_the_me_plant_flies_the_cs_plant_trajectory(fmi_dir, cs_loops):
    """The paper scenario (CGNFTSMC, h = 1 ms) for LOOP_STOP s under the master of me_master.py,
    the plant as ME integrated by CVODE between controller samples (inputs held, CVODE
    re-initialised at each sample): its position stays within LOOP_TOL of the same master's with
    the CS plant at every sample, and the loop tracks (2.24 m off the helix at t = 0, within
    TRACK_TOL of it on the last half second)."""
    cs = cs_loops(fmi_dir)
    me = paper_loop(fmi_dir, LOOP_STOP, H, plant="me", rtol=LOOP_RTOL)
    diff = float(np.abs(me["plant"][:, :3] - cs["plant"][:, :3]).max())
    assert diff <= LOOP_TOL, f"max |position difference| {diff:.3g} m"
    error = np.linalg.norm(me["plant"][:, :3] - me["reference"][:, :3], axis=1)
    assert error[0] > 2.0 and error[me["t"] >= LOOP_STOP - 0.5].max() < TRACK_TOL
