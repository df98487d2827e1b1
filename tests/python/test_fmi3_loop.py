"""The FMI 3.0 FMUs (target/fmu/fmi3, ./build-fmu) run as the FMI 2.0 ones do: the loop of the four
FMUs under the same hand-written master (tests/python/jacobi.py) gives every connected value at
every step bit for bit, and fmpy's own simulate_fmu runs each FMI 3.0 FMU to the FMI 2.0 FMU's
result."""

from pathlib import Path

import fmpy
import numpy as np
import pytest

from jacobi import jacobi_loop  # tests/python/jacobi.py

ROOT = Path(__file__).resolve().parents[2]
FMI2 = ROOT / "target" / "fmu"
FMI3 = FMI2 / "fmi3"
MODELS = ("QuadrotorController", "QuadrotorPlant", "QuadrotorScenario", "QuadrotorSensor")


@pytest.fixture(scope="module")
def fmi3_dir() -> Path:
    missing = [m for m in MODELS if not (FMI3 / f"{m}.fmu").is_file()]
    if missing:
        pytest.fail(f"{FMI3}: {missing} missing: run ./build-fmu")
    return FMI3


def test_the_fmi3_loop_is_the_fmi2_loop_bit_for_bit(fmi3_dir):
    two = jacobi_loop(FMI2, 2.0 - 5e-4, 1e-3, zero_start=False, log_all=True)
    three = jacobi_loop(fmi3_dir, 2.0 - 5e-4, 1e-3, zero_start=False, log_all=True)
    assert two["all"].shape == three["all"].shape and two["all"].shape[0] == 2000
    differ = np.flatnonzero((two["all"] != three["all"]).any(axis=1))
    assert differ.size == 0, f"first differing step {differ[:1]}"
    assert two["ise"].tobytes() == three["ise"].tobytes()
    # The loop flew: the plant left the ground towards the helix.
    assert np.ptp(two["z"]) > 0.05


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_simulates_the_fmi3_fmu_as_the_fmi2_one(fmi3_dir, model):
    kw = dict(stop_time=0.2, output_interval=1e-3, step_size=1e-3)
    three = fmpy.simulate_fmu(str(fmi3_dir / f"{model}.fmu"), **kw)
    two = fmpy.simulate_fmu(str(FMI2 / f"{model}.fmu"), **kw)
    names = [n for n in two.dtype.names if n != "time"]
    assert names and set(names) <= set(three.dtype.names)
    for n in names:
        assert two[n].tobytes() == three[n].tobytes(), n
