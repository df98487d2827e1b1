"""An independent importer: rust-fmi's `fmi` crate (crates.io) loads the packaged FMUs, FMI 2.0 and
FMI 3.0, and runs the four-FMU loop (crates/fmi-import-check, its own workspace: the importer's
bindgen build needs libclang, which make test's set-up installs), then the loop again with the
plant loaded as Model Exchange and integrated by the master (classical RK4, the co-simulation
plant's arithmetic). Its four runs must equal each other bit for bit (the binary checks), and its
ISE must equal, bit for bit, what fmpy gives under the same Jacobi master
(tests/python/jacobi.py): three importers, one answer."""

import struct
import subprocess
from pathlib import Path

import pytest

from jacobi import jacobi_loop  # tests/python/jacobi.py

ROOT = Path(__file__).resolve().parents[2]
CRATE = ROOT / "crates" / "fmi-import-check"
TARGET = ROOT / "target" / "fmi-import-check"
FMU_DIR = ROOT / "target" / "fmu"


@pytest.fixture(scope="module")
def checker() -> Path:
    if not (FMU_DIR / "fmi3" / "QuadrotorPlant.fmu").is_file():
        pytest.fail(f"{FMU_DIR}/fmi3 missing: run ./build-fmu")
    # The dev profile, as make lint's clippy of the crate, so that the two share their build
    # scripts (bindgen): 2000 steps of a loop whose arithmetic is in the FMUs need no optimiser.
    subprocess.run(["cargo", "build", "--locked", "--manifest-path",
                    str(CRATE / "Cargo.toml"), "--target-dir", str(TARGET)],
                   check=True, timeout=1200)
    return TARGET / "debug" / "fmi-import-check"


def test_rust_fmi_runs_both_versions_and_agrees_with_fmpy(checker):
    proc = subprocess.run([str(checker), str(FMU_DIR)], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "FMI 2.0 and FMI 3.0: 96000 values each, equal bit for bit" in proc.stdout
    assert ("Model Exchange plant (RK4 by the master), FMI 2.0 and FMI 3.0: 96000 values each, "
            "equal bit for bit to co-simulation") in proc.stdout
    ise_line = next(line for line in proc.stdout.splitlines() if line.startswith("ise "))
    rust_fmi = [struct.unpack(">d", bytes.fromhex(h))[0] for h in ise_line.split()[1:]]
    fmpy = jacobi_loop(FMU_DIR, 2.0 - 5e-4, 1e-3, zero_start=False)["ise"]
    assert [struct.pack(">d", v) for v in rust_fmi] == [struct.pack(">d", v) for v in fmpy]
    assert rust_fmi[2] > 0  # the loop ran: z starts 2 m below the helix


def test_a_broken_fmu_makes_the_checker_fail(checker, tmp_path):
    """The checker can fail: an FMI 3.0 directory without the plant."""
    (tmp_path / "fmi3").mkdir()
    for fmu in FMU_DIR.glob("*.fmu"):
        (tmp_path / fmu.name).write_bytes(fmu.read_bytes())
    for fmu in (FMU_DIR / "fmi3").glob("*.fmu"):
        if fmu.stem != "QuadrotorPlant":
            (tmp_path / "fmi3" / fmu.name).write_bytes(fmu.read_bytes())
    proc = subprocess.run([str(checker), str(tmp_path)], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 1 and "QuadrotorPlant" in proc.stderr, proc.stderr
