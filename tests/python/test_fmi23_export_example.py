"""The ``fmi23-export`` crate's example model round-trips through fmpy.

``crates/fmi23-export/examples/minimal.rs`` (``y = k·u``, ``x`` integrates ``y``) is built as a
shared library, packaged as ``Gain.fmu`` by the ``minimal_fmu`` example, validated and simulated
with fmpy; nothing of the quadrotor is involved.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
SO = ROOT / "target" / "debug" / "examples" / "libminimal.so"


def _cargo(*args: str) -> None:
    r = subprocess.run(["cargo", *args], cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, r.stderr


@pytest.fixture(scope="module")
def gain_fmu(tmp_path_factory) -> Path:
    if shutil.which("cargo") is None:
        pytest.skip("cargo not on PATH")
    if not sys.platform.startswith("linux"):
        pytest.skip("the example is packaged for linux64 only")
    out = tmp_path_factory.mktemp("fmi23-export")
    _cargo("build", "--quiet", "-p", "fmi23-export", "--example", "minimal")
    _cargo("run", "--quiet", "-p", "fmi23-export", "--features", "tools", "--example",
           "minimal_fmu", "--", str(out), str(SO))
    fmu = out / "Gain.fmu"
    assert fmu.is_file()
    return fmu


def test_example_fmu_is_valid(gain_fmu):
    assert validate_fmu(str(gain_fmu)) == []
    md = read_model_description(str(gain_fmu))
    assert md.coSimulation.modelIdentifier == "Gain"
    assert md.generationTool.startswith("fmi23-export ")
    by_name = {v.name: v for v in md.modelVariables}
    assert by_name["u"].causality == "input"
    assert by_name["k"].causality == "parameter"
    assert {o.variable.name for o in md.outputs} == {"y", "x"}


def test_example_fmu_simulates(gain_fmu):
    res = simulate_fmu(str(gain_fmu), stop_time=1.0, output_interval=0.01,
                       start_values={"k": 2.0, "u": 3.0}, output=["y", "x"])
    assert np.allclose(res["y"], 6.0)
    assert res["x"][0] == pytest.approx(0.0)
    assert np.allclose(res["x"], 6.0 * res["time"], atol=1e-9)
    assert res["x"][-1] == pytest.approx(6.0)
