"""Smoke test of the Python benchmarks (bench/pybench.py --quick): every section on tiny sizes,
so the benchmark code cannot rot. Timings are not checked (speed is measured by ``make bench``,
never asserted); what is checked is that every route ran and that the routes that fly the same
law agree (our FMUs and the PythonFMU peer: the same ISE)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PASSTHROUGH = ROOT / "target" / "bench" / "fmu" / "Passthrough.fmu"


@pytest.fixture(scope="module")
def quick(tmp_path_factory, fmu_dir):
    if not PASSTHROUGH.is_file():
        pytest.skip(f"{PASSTHROUGH} absent (make bench-fmu)")
    pytest.importorskip("pythonfmu")
    out = tmp_path_factory.mktemp("bench") / "python.json"
    r = subprocess.run([sys.executable, str(ROOT / "bench" / "pybench.py"), "--quick",
                        "--out", str(out)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(out.read_text())


def test_every_route_ran(quick):
    routes = quick["loop"]["routes"]
    for name in ("fmpy loop: ours", "fmpy loop: floor", "fmpy loop: peer",
                 "fmpy loop: ours, 3 FMUs", "fmpy loop: floor, 3 FMUs",
                 "quadfmu.simulate (package)", "container (fmpy, one doStep)"):
        assert name in routes, name
        assert routes[name]["total"]["median"] > 0
    assert quick["steps"]["fmpy_loop"]["ours"]["points"]
    assert [p["substeps"] for p in quick["substeps"]["ours"]["points"]] == [1, 4]
    assert [p["workers"] for p in quick["dask"]["points"]] == [1, 2]
    assert all(p["failed"] == 0 for p in quick["dask"]["points"])
    tuner = quick["tuner"]
    assert [(p["variant"], p["workers"]) for p in tuner["points"]] == [
        ("case per task", 1), ("case per task", 2), ("6 cases per task", 1), ("6 cases per task", 2)]
    assert all(p["failed"] == 0 and p["median"] > 0 for p in tuner["points"])
    assert tuner["serial"]["median"] > 0 and tuner["serial"]["setup_us"] > 0


def test_the_peer_flies_our_law(quick):
    routes = quick["loop"]["routes"]
    ours, peer = routes["fmpy loop: ours"]["ise"], routes["fmpy loop: peer"]["ise"]
    assert peer == pytest.approx(ours, rel=1e-6, abs=1e-12)


def test_the_three_fmu_loop_flies_the_same_run(quick):
    # The scenario FMU's reference and disturbance at t_k are the arrays the two-FMU loop reads
    # (sampled from the same FMU), so the runs are the same to the last bit.
    routes = quick["loop"]["routes"]
    assert routes["fmpy loop: ours, 3 FMUs"]["ise"] == routes["fmpy loop: ours"]["ise"]


def test_case_cost_runs_the_training_batch_and_repeats_it(tmp_path, fmu_dir):
    # bench/case_cost.py (BENCHMARKS.md: what one tuning case costs) on short horizons: the seven
    # training cases each round, and a second run of the batch (after fmi2Reset) the first's to
    # the last bit.
    loop = Path(fmu_dir) / "QuadrotorLoop.fmu"
    if not loop.is_file():
        pytest.skip(f"{loop} absent (./build-fmu)")
    out = tmp_path / "metrics.json"
    r = subprocess.run([sys.executable, str(ROOT / "bench" / "case_cost.py"), "--fmu", str(loop),
                        "--rounds", "2", "--stop", "0.2", "--metrics", str(out)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    assert r.stderr.count("ms CPU per case") == 2
    first, second = json.loads(out.read_text())
    assert len(first) == 7 and all(c["error"] is None and c["metrics"] for c in first.values())
    assert second == first
