"""The packaged binaries driven from C (tests/native/fmu_smoke.c): dlopen, a variadic C logger,
a closed loop to a step reference, and status checks. The same source must also compile with
mingw-w64 against the win64 import names; `make wine-test` (tests/native/wine-compare.sh) runs
it on the packaged win64 DLLs under Wine and compares with linux64 bit for bit."""

import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "tests/native/fmu_smoke.c"
FMUS = {n: ROOT / f"target/fmu/{n}.fmu" for n in ("QuadrotorController", "QuadrotorPlant")}


@pytest.fixture(scope="module")
def libs(tmp_path_factory):
    if not all(p.exists() for p in FMUS.values()):
        pytest.skip("target/fmu/*.fmu absent: run ./build-fmu first")
    out = tmp_path_factory.mktemp("native")
    paths = {}
    for name, fmu in FMUS.items():
        with zipfile.ZipFile(fmu) as z:
            z.extractall(out / name)
        paths[name] = out / name / "binaries/linux64" / f"{name}.so"
    return out, paths


def test_c_host_runs_the_closed_loop(libs):
    out, paths = libs
    exe = out / "fmu_smoke"
    subprocess.run(["gcc", "-O1", "-Wall", "-Wextra", "-Werror", "-o", str(exe), str(SRC), "-ldl"],
                   check=True)
    proc = subprocess.run(
        [str(exe), str(paths["QuadrotorController"]), str(paths["QuadrotorPlant"]), "5000"],
        capture_output=True, text=True, timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    state = [float.fromhex(v) for v in proc.stdout.split()]
    assert len(state) == 12
    # 5 s after a step to (1, 0.5, 2), psi = 1 rad, under constant disturbances.
    for got, want in zip(state[:3] + state[5:6], [1.0, 0.5, 2.0, 1.0]):
        assert abs(got - want) < 0.01, state
    # Every message went through the C logger, including the refused calls.
    for needle in ("no model with GUID", "not finite", "cannot set output", "does not match"):
        assert needle in proc.stderr, proc.stderr


def test_c_host_compiles_for_win64(tmp_path):
    if shutil.which("x86_64-w64-mingw32-gcc") is None:
        pytest.fail("x86_64-w64-mingw32-gcc missing: apt-get install gcc-mingw-w64-x86-64")
    subprocess.run(["x86_64-w64-mingw32-gcc", "-O1", "-Wall", "-Wextra", "-Werror", "-o",
                    str(tmp_path / "fmu_smoke.exe"), str(SRC)], check=True)


def test_c_host_traces_the_loop_with_the_sensor(libs):
    """The trace `make wine-test` compares across platforms, with QuadrotorSensor in the loop:
    28 values a row (command, plant state, measured pose and rates), the measurement the plant's
    state plus noise of the stated sigmas, and the run differing from the one without it."""
    out, paths = libs
    sensor_fmu = ROOT / "target/fmu/QuadrotorSensor.fmu"
    if not sensor_fmu.exists():
        pytest.skip("target/fmu/QuadrotorSensor.fmu absent: run ./build-fmu first")
    with zipfile.ZipFile(sensor_fmu) as z:
        z.extractall(out / "QuadrotorSensor")
    sensor = out / "QuadrotorSensor/binaries/linux64/QuadrotorSensor.so"
    exe = out / "fmu_smoke_trace"
    subprocess.run(["gcc", "-O1", "-Wall", "-Wextra", "-Werror", "-o", str(exe), str(SRC), "-ldl"],
                   check=True)
    base = [str(exe), str(paths["QuadrotorController"]), str(paths["QuadrotorPlant"]), "500", "1",
            "trace"]
    with_sensor = subprocess.run(base + [str(sensor)], capture_output=True, text=True, timeout=120)
    without = subprocess.run(base, capture_output=True, text=True, timeout=120)
    assert with_sensor.returncode == 0 and without.returncode == 0, with_sensor.stderr
    rows = [line.split() for line in with_sensor.stdout.splitlines() if line[:1].isdigit()]
    assert len(rows) == 500 and all(len(r) == 29 for r in rows)
    import struct

    def value(bits: str) -> float:
        return struct.unpack("<d", bytes.fromhex(bits)[::-1])[0]

    errors = [[value(r[17 + i]) - value(r[5 + i]) for i in range(12)] for r in rows]
    pose_sd = (sum(e[0] ** 2 for e in errors) / len(errors)) ** 0.5
    rate_sd = (sum(e[6] ** 2 for e in errors) / len(errors)) ** 0.5
    assert 0.8e-3 < pose_sd < 1.2e-3 and 0.8e-2 < rate_sd < 1.2e-2, (pose_sd, rate_sd)
    assert with_sensor.stdout != without.stdout


def test_c_host_fmi3_mode_traces_the_fmi2_loop_bit_for_bit(libs):
    """`fmu_smoke fmi3 ...` (the mode `make aarch64-test` runs on both platforms) drives the same
    binaries through the FMI 3.0 API: the trace is the FMI 2.0 one to the last bit, every
    message goes through the FMI 3.0 logger under FMI 3.0's function names, and the closing status
    checks (NaN input discarded, an output refused, a wrong communication point) pass."""
    out, paths = libs
    exe = out / "fmu_smoke_fmi3"
    subprocess.run(["gcc", "-O1", "-Wall", "-Wextra", "-Werror", "-o", str(exe), str(SRC), "-ldl"],
                   check=True)
    args = [str(paths["QuadrotorController"]), str(paths["QuadrotorPlant"]), "800", "1", "trace"]
    v2 = subprocess.run([str(exe)] + args, capture_output=True, text=True, timeout=120)
    v3 = subprocess.run([str(exe), "fmi3"] + args, capture_output=True, text=True, timeout=120)
    assert v2.returncode == 0 and v3.returncode == 0, v3.stderr
    assert sum(line[:1].isdigit() for line in v3.stdout.splitlines()) == 800
    assert v3.stdout == v2.stdout
    assert "fmi2" not in v3.stderr and "fmi3DoStep: currentCommunicationPoint" in v3.stderr, v3.stderr
    assert v3.stderr.replace("fmi3SetFloat64", "fmi2SetReal").replace("fmi3", "fmi2") \
        == v2.stderr.replace("fmi2Instantiate", "fmi2InstantiateCoSimulation")
