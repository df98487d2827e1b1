"""``paper`` (Table 3 three ways) and pose noise. The report (protocol 2) is tests/python/test_report.py."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np

from quadfmu.names import CONTROLLERS
from quadfmu import run


def test_paper_prints_table3_beside_table2_and_tuned(fmu_dir: Path, tmp_path: Path):
    r = subprocess.run([sys.executable, "-m", "quadfmu", "paper", "--stop", "0.5", "--no-csv",
                        "--no-plots", "--fmu-dir", str(fmu_dir), "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert "table2" in summary["sets"]
    tuned = sorted(p.stem for p in (Path(__file__).parents[2] / "tuning").glob("*.json")
                   if p.stem in CONTROLLERS)
    if tuned:
        assert "tuned" in summary["sets"]
    table2 = summary["sets"]["table2"]
    assert set(table2["ise"]) == {"CGNFTSMC", "NFTSMC", "PD+ESO", "PID-PID"}
    # The Table 2 set really is applied: the positions' p/q = 5/3 differs from the defaults.
    assert all(Path(p).name == "paper-table2.json" for p in table2["gains"]["CGNFTSMC"])
    rows = [line for line in r.stdout.splitlines() if line.split()[:2] == ["CGNFTSMC", "paper"]]
    assert rows and "0.4713" in rows[0]


def test_pose_noise_reaches_the_controller_only_and_is_reproducible(fmu_dir: Path):
    # The noise is QuadrotorSensor's (tests/python/test_sensor.py): the controller reads its
    # measured pose, the plant's log and the metrics the true one.
    # Hover at the start point (init.z = reference z = 1): without noise the torques stay ~0.
    cfg = dict(fmu_dir=fmu_dir, stop=0.5, start_values={"plant.init.z": 1.0})
    clean = run(3, "hover", **cfg)
    noisy = run(3, "hover", **cfg, pose_noise=(1e-3, 1e-3, 5))
    again = run(3, "hover", **cfg, pose_noise=(1e-3, 1e-3, 5))
    # The plant starts where it starts; the controller's first command already differs.
    assert np.array_equal(clean.cols(("x", "y", "z"))[0], noisy.cols(("x", "y", "z"))[0])
    assert not np.array_equal(clean.col("tau_x"), noisy.col("tau_x"))
    assert np.array_equal(noisy.data, again.data)
    tv = lambda r: np.abs(np.diff(r.cols(("tau_x", "tau_y", "tau_z")), axis=0)).sum()  # noqa: E731
    assert tv(noisy) > 10 * tv(clean)
