"""Issue 20, installable anywhere: ``make dist``'s wheel carries the FMUs, the gains sets and the
vehicle presets; installed into a fresh venv outside the repository, ``quadfmu run`` and
``quadfmu.run`` work from a temporary directory, with results under it (before: "FMU not found:
<cwd>/target/fmu/QuadrotorController.fmu", "no <cwd>/vehicles/hummingbird.json (presets: )")."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

from quadfmu.paths import fmus_present, repo_root

ROOT = repo_root()


@pytest.fixture(scope="module")
def dist(tmp_path_factory, fmu_dir: Path) -> Path:
    if not fmus_present(fmu_dir):
        pytest.skip("target/fmu/*.fmu absent: run ./build-fmu first")
    pytest.importorskip("wheel")  # requirements.txt: the wheel is built offline
    out = tmp_path_factory.mktemp("dist")
    subprocess.run([sys.executable, str(ROOT / "scripts" / "build_dist.py"), "--out", str(out),
                    "--fmu-dir", str(fmu_dir)], check=True, capture_output=True, timeout=300)
    return out


def test_dist_holds_the_wheel_fmus_ssp_ssv_and_checksums(dist: Path) -> None:
    sums = dict(reversed(line.split("  ", 1)) for line in
                (dist / "SHA256SUMS").read_text().splitlines())
    for name in ("QuadrotorController.fmu", "QuadrotorPlant.fmu", "QuadrotorScenario.fmu",
                 "QuadrotorSensor.fmu", "QuadrotorLoop.ssp", "tuning/cgnftsmc.ssv",
                 "tuning/hummingbird/pid.ssv"):
        assert name in sums, name
    wheel = next(dist.glob("quadfmu-*.whl"))
    assert wheel.name in sums
    for name, digest in sums.items():
        assert hashlib.sha256((dist / name).read_bytes()).hexdigest() == digest, name
    names = set(zipfile.ZipFile(wheel).namelist())
    for data in ("quadfmu/data/fmu/QuadrotorController.fmu", "quadfmu/data/fmu/QuadrotorSensor.fmu",
                 "quadfmu/data/tuning/cgnftsmc.json", "quadfmu/data/tuning/hummingbird/pid.json",
                 "quadfmu/data/vehicles/hummingbird.json"):
        assert data in names, data


def test_the_wheel_runs_from_anywhere(dist: Path, tmp_path: Path) -> None:
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True,
                   timeout=120)
    python = venv / "bin" / "python"
    wheel = next(dist.glob("quadfmu-*.whl"))
    # this venv's pip installs into the new one (no network: --no-deps, --no-index)
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--quiet",
                    "--no-deps", "--no-index", str(wheel)], check=True, timeout=300)
    # the dependencies (fmpy, numpy, ...) from this venv, after the new venv's own packages
    site = Path(subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig."
                                "get_paths()['purelib'])"], capture_output=True, text=True,
                               check=True).stdout.strip())
    (site / "zz_deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    work = tmp_path / "work"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "QUADFMU_FMU_DIR")}

    def run(*args: str, **kw) -> subprocess.CompletedProcess:
        return subprocess.run(list(args), cwd=work, env={**env, **kw.pop("env", {})},
                              capture_output=True, text=True, timeout=300)

    proc = run(str(venv / "bin" / "quadfmu"), "run", "--stop", "0.5", "--no-plots")
    assert proc.returncode == 0, proc.stderr
    assert "CGNFTSMC" in proc.stdout
    written = list((work / "results" / "run").rglob("paper_cgnftsmc.json"))
    assert len(written) == 1, proc.stdout
    proc = run(str(venv / "bin" / "quadfmu"), "run", "--vehicle", "hummingbird", "--gains",
               "hummingbird/pid", "--scenario", "hover", "--stop", "0.5", "--no-plots", "--json")
    assert proc.returncode == 0, proc.stderr
    code = (
        "import quadfmu, pathlib\n"
        "assert pathlib.Path(quadfmu.__file__).is_relative_to(pathlib.Path(r'%s'))\n"
        "r = quadfmu.run('pid', 'hover', stop=0.3, gains='pid')\n"
        "print(len(r), r.settings['fmu_dir'])\n" % venv)
    proc = run(str(python), "-c", code)
    assert proc.returncode == 0, proc.stderr
    n, fmu_dir = proc.stdout.split()
    assert n == "300" and fmu_dir.startswith(str(venv)), proc.stdout
    # QUADFMU_FMU_DIR overrides the installed FMUs
    proc = run(str(venv / "bin" / "quadfmu"), "run", "--stop", "0.1", "--no-plots",
               env={"QUADFMU_FMU_DIR": str(tmp_path / "nowhere")})
    assert proc.returncode == 2 and str(tmp_path / "nowhere") in proc.stderr, proc.stderr
