"""The FMU Compliance Checker (modelica-tools/FMUComplianceChecker, `fmuCheck.<platform>`) on every
FMI 2.0 FMU: XML and co-simulation for all four, XML and Model Exchange for the plant, with an
input file that moves it (thrust 10 % above hover, a small roll torque), so the ME run is not a
hover. The checker is not on any package registry (its build downloads FMI Library from GitHub),
so these tests run where ``FMUCHK`` names a built checker and are skipped elsewhere, CI included;
the figures of the last local run are in docs/book/src/fmus.md."""

from __future__ import annotations

import csv
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

MODELS = ["QuadrotorController", "QuadrotorPlant", "QuadrotorScenario", "QuadrotorSensor"]
INPUTS = "time,thrust,tau_x\n0,21.582,0.002\n1,21.582,0.002\n"


@pytest.fixture(scope="module")
def fmucheck() -> Path:
    exe = os.environ.get("FMUCHK")
    if not exe or not Path(exe).is_file():
        pytest.skip("FMUCHK does not name a built FMU Compliance Checker (fmuCheck.linux64)")
    return Path(exe)


def _check(fmucheck: Path, fmu: Path, mode: str, tmp: Path, inputs: str | None = None):
    """Run the checker; (summary counts, result rows)."""
    work = tmp / f"{fmu.stem}-{mode}"
    work.mkdir()
    shutil.copy(fmu, work)
    args = [str(fmucheck), "-k", mode, "-s", "1", "-h", "1e-4", "-l", "3",
            "-o", "out.csv", "-e", "err.log", "-t", str(work)]
    if inputs is not None:
        (work / "in.csv").write_text(inputs)
        args += ["-i", "in.csv"]
    proc = subprocess.run(args + [fmu.name], cwd=work, capture_output=True, text=True,
                          timeout=300)
    log = (work / "err.log").read_text()
    assert proc.returncode == 0, log
    counts = {k: int(n) for n, k in re.findall(r"(\d+) (warning\(s\) and error\(s\)|Warning"
                                                 r"\(s\)|Error\(s\))", log)}
    with open(work / "out.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return counts, rows, log


@pytest.mark.parametrize("model", MODELS)
def test_co_simulation_has_no_finding(fmucheck, fmu_dir, tmp_path, model):
    counts, rows, log = _check(fmucheck, fmu_dir / f"{model}.fmu", "cs", tmp_path)
    assert counts == {"warning(s) and error(s)": 0, "Warning(s)": 0, "Error(s)": 0}, log
    assert float(rows[-1]["time"]) == pytest.approx(1.0)


def test_plant_model_exchange_has_no_finding_and_follows_co_simulation(fmucheck, fmu_dir,
                                                                     tmp_path):
    """The checker's own ME master (forward Euler, h = 1e-4 s) against its CS run of the same
    inputs (our RK4): the plant climbs about 0.49 m in 1 s; Euler's error is ~5e-5 m."""
    plant = fmu_dir / "QuadrotorPlant.fmu"
    me, me_rows, log = _check(fmucheck, plant, "me", tmp_path, INPUTS)
    assert me == {"warning(s) and error(s)": 0, "Warning(s)": 0, "Error(s)": 0}, log
    _, cs_rows, _ = _check(fmucheck, plant, "cs", tmp_path, INPUTS)
    z_me, z_cs = float(me_rows[-1]["z"]), float(cs_rows[-1]["z"])
    assert z_cs > 0.4 and abs(z_me - z_cs) < 1e-3, (z_me, z_cs)
    assert float(me_rows[-1]["phi"]) > 1e-4
