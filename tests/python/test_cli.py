"""The command line through the real FMUs (``python -m quadfmu``, as a subprocess)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "quadfmu", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=300)


def test_unknown_parameter_fails_with_message(fmu_dir: Path, tmp_path: Path) -> None:
    proc = _cli("run", "--fmu-dir", str(fmu_dir), "--stop", "0.1", "--param", "no.such.gain=1",
                "--out", str(tmp_path), cwd=tmp_path)
    assert proc.returncode != 0
    assert "unknown variable 'no.such.gain'" in proc.stderr
    assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert proc.stdout == ""


def test_refused_value_carries_the_fmu_message(fmu_dir: Path, tmp_path: Path) -> None:
    proc = _cli("run", "--fmu-dir", str(fmu_dir), "--stop", "0.1", "--param", "x.k1=-1",
                "--out", str(tmp_path), cwd=tmp_path)
    assert proc.returncode != 0
    line = proc.stderr.strip()
    assert "Traceback" not in line and len(line.splitlines()) == 1
    head, _, logged = line.partition(" returned ")
    # the variable the user set first, then the FMU's call and its own message
    assert head.startswith("quadfmu: error: controller: x.k1 = -1 refused: fmi2"), line
    status, _, message = logged.partition(": ")
    assert status in ("Discard", "Error"), line
    assert "x.k1" in message, f"the FMU's own message is missing from {line!r}"


def test_json_output_parses(fmu_dir: Path, tmp_path: Path) -> None:
    proc = _cli("run", "--fmu-dir", str(fmu_dir), "--controller", "pdeso", "--stop", "2",
                "--param", "plant.m=2.0", "--json", "--no-plots", "--csv", "--out", str(tmp_path),
                cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(proc.stdout)
    assert doc["settings"]["controller"] == 3 and doc["settings"]["stop"] == 2.0
    assert set(doc["metrics"]["ise"]) == {"x", "y", "z"}
    assert doc["metrics"]["samples"] == 2000 and doc["metrics"]["finite"] is True
    assert doc["versions"]["fmpy"] and doc["plant_parameters"]["m"] == 2.0
    assert (tmp_path / "paper_pdeso.csv").is_file() and (tmp_path / "paper_pdeso.json").is_file()
