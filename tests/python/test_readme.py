"""The README's plain-fmpy closed loop runs as written and tracks the helix."""

import re
import runpy
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def test_readme_fmpy_loop_runs_and_tracks(monkeypatch, tmp_path, capsys):
    if not (ROOT / "target/fmu/QuadrotorController.fmu").exists():
        pytest.skip("target/fmu/*.fmu absent: run ./build-fmu first")
    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    code = next(b for b in blocks if "FMU2Slave" in b)
    script = tmp_path / "readme_loop.py"
    script.write_text(code)
    monkeypatch.chdir(ROOT)
    runpy.run_path(str(script), run_name="__main__")
    printed = capsys.readouterr().out.strip().splitlines()[-1]
    x, y, z = (float(v) for v in printed.strip("[]").split(","))
    # 20 s on the helix: within 3 cm of (cos 10, sin 10, 6).
    import math

    assert abs(x - math.cos(10)) < 0.03 and abs(y - math.sin(10)) < 0.03 and abs(z - 6) < 0.03
