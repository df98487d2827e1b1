"""``paper`` (Table 3 three ways), pose noise, and the tuning report's tables and figures."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from quadfmu.names import CONTROLLERS
from quadfmu import run
from quadfmu.report import SETS, markdown, plot_convergence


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


def _fake_report() -> dict:
    case = {"ise": {"x": 0.1, "y": 0.2, "z": 0.3}, "J": 0.6, "rms_mm": {"x": 1, "y": 2, "z": 3},
            "chatter": 0.01, "peak_tilt_deg": 30.0, "max_abs_error": {}, "finite": True,
            "startup_peak_m": 1.25}
    cases = {c: dict(case) for c in ("paper", "paper+noise", "figure8", "gusts", "heavy")}
    return {"results": {k: {s: cases for s in SETS} for k in CONTROLLERS}}


def test_report_tables_list_every_controller_and_set():
    text = markdown(_fake_report())
    assert text.count("| paper Table 3 |") == 4
    for s in SETS:
        assert text.count(f"| {s} |") >= 4
    assert "| CGNFTSMC | paper Table 3 | 0.4713 | 0.3208 | 1.287 |" in text
    # the start-up's peak error beside the late RMS, in both tables
    assert "start-up peak" in text.splitlines()[0] and "| 1.00, 2.00, 3.00 | 1.250 |" in text
    assert "/ 3.00 / 1.250 |" in text


def test_convergence_plot_draws_best_so_far_per_controller(tmp_path: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    for key in ("cgnftsmc", "pid"):
        conv = [[0, 5.0, True], [1, 1e4, False], [2, 3.0, True], [3, 4.0, True]]
        (tmp_path / f"{key}.json").write_text(json.dumps({"convergence": conv}))
    captured = {}
    real_savefig = plt.Figure.savefig

    def spy(fig, path, *a, **k):
        ax = fig.axes[0]
        captured["lines"] = [(l.get_label(), list(l.get_xdata()), list(l.get_ydata()))
                             for l in ax.get_lines()]
        captured["ylabel"] = ax.get_ylabel()
        return real_savefig(fig, path, *a, **k)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(plt.Figure, "savefig", spy)
        plot_convergence(tmp_path, tmp_path / "c.png")
    assert (tmp_path / "c.png").stat().st_size > 0
    assert [l[0] for l in captured["lines"]] == ["CGNFTSMC (J = 3)", "PID-PID (J = 3)"]
    assert captured["lines"][0][1:] == ([1, 2, 3, 4], [5.0, 5.0, 3.0, 3.0])
    assert "best feasible J" in captured["ylabel"]
