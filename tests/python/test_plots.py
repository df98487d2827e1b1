"""Figures are produced from a synthetic run (no FMU needed)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from quadfmu.names import CONTROLLER_OUTPUTS, DISTURBANCE, PAPER_ISE, PLANT_OUTPUTS, REFERENCE, TRUE_LUMPED
from quadfmu.plots import plot_comparison, plot_run
from quadfmu.results import RunResult


def _synthetic(n: int = 500) -> RunResult:
    columns = ("t",) + PLANT_OUTPUTS + REFERENCE + CONTROLLER_OUTPUTS + DISTURBANCE + TRUE_LUMPED
    rng = np.random.default_rng(1)
    data = rng.normal(scale=0.1, size=(n, len(columns)))
    data[:, 0] = np.arange(n) * 0.01
    return RunResult(columns, data, 0.01, n * 0.01, settings={"controller": 1, "scenario": "paper"})


def test_plots_are_written(tmp_path: Path) -> None:
    result = _synthetic()
    files = plot_run(result, tmp_path, "demo", "demo")
    files.append(plot_comparison({1: result, 2: result}, {1: [0.1, 0.2, 0.3], 2: [0.2, 0.3, 0.4]},
                                 tmp_path / "comparison.png", PAPER_ISE))
    assert len(files) == 5
    for f in files:
        assert f.is_file() and f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
