"""The CLI's bad-input classes (docs/RELIABILITY.md): a missing, corrupt or wrong-model .fmu, a bad
``--param`` or ``--change``, an unwritable output directory. Each ends with one clear line on
stderr and exit status 2, no traceback, and no result files left behind as if complete."""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

FMUS = ("QuadrotorController", "QuadrotorPlant", "QuadrotorScenario")


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "quadfmu", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=300)


def _fails_cleanly(proc: subprocess.CompletedProcess, *needles: str) -> str:
    """Exit 2, exactly one stderr line starting ``quadfmu: error:`` with each needle, no traceback."""
    line = proc.stderr.strip()
    assert proc.returncode == 2, (proc.returncode, proc.stderr)
    assert "Traceback" not in proc.stderr, proc.stderr
    assert len(line.splitlines()) == 1, proc.stderr
    assert line.startswith("quadfmu: error: "), line
    for n in needles:
        assert n in line, (n, line)
    assert proc.stdout == ""
    return line


def _files(d: Path) -> list[Path]:
    return sorted(p for p in d.rglob("*") if p.is_file()) if d.exists() else []


@pytest.fixture()
def fmu_copy(fmu_dir: Path, tmp_path: Path) -> Path:
    """A private copy of the FMU directory to break."""
    d = tmp_path / "fmus"
    d.mkdir()
    for n in FMUS:
        shutil.copy(fmu_dir / f"{n}.fmu", d)
    return d


def _run(fmus: Path, out: Path, *extra: str) -> subprocess.CompletedProcess:
    return _cli("run", "--fmu-dir", str(fmus), "--stop", "0.2", "--no-plots", "--out", str(out),
                *extra, cwd=fmus.parent)


def test_missing_fmu(fmu_copy: Path, tmp_path: Path) -> None:
    (fmu_copy / "QuadrotorPlant.fmu").unlink()
    out = tmp_path / "out"
    _fails_cleanly(_run(fmu_copy, out), "QuadrotorPlant.fmu")
    assert _files(out) == []
    _fails_cleanly(_run(tmp_path / "nowhere", out), "not found")


def test_corrupt_fmu(fmu_copy: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    (fmu_copy / "QuadrotorController.fmu").write_bytes(b"PK\x03\x04 this is not a zip archive")
    _fails_cleanly(_run(fmu_copy, out), "QuadrotorController")
    # A truncated archive.
    good = (tmp_path / "good.fmu")
    shutil.copy(fmu_copy / "QuadrotorPlant.fmu", good)
    data = good.read_bytes()
    (fmu_copy / "QuadrotorController.fmu").write_bytes(data[: len(data) // 2])
    _fails_cleanly(_run(fmu_copy, out))
    assert _files(out) == []


def test_fmu_without_its_binary(fmu_copy: Path, tmp_path: Path) -> None:
    src = fmu_copy / "QuadrotorPlant.fmu"
    stripped = tmp_path / "stripped.fmu"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(stripped, "w") as zout:
        for item in zin.infolist():
            if not item.filename.startswith("binaries/"):
                zout.writestr(item, zin.read(item.filename))
    shutil.move(stripped, src)
    out = tmp_path / "out"
    _fails_cleanly(_run(fmu_copy, out))
    assert _files(out) == []


def test_wrong_model_fmu(fmu_copy: Path, tmp_path: Path) -> None:
    shutil.copy(fmu_copy / "QuadrotorScenario.fmu", fmu_copy / "QuadrotorController.fmu")
    out = tmp_path / "out"
    _fails_cleanly(_run(fmu_copy, out), "QuadrotorController.fmu")
    assert _files(out) == []


@pytest.mark.parametrize(
    "args, needle",
    [
        (("--param", "x.k1"), "expected NAME=VALUE"),
        (("--param", "x.k1=abc"), "x.k1"),
        (("--param", "no.such.gain=1"), "unknown variable 'no.such.gain'"),
        (("--param", "x.k1=-1"), "x.k1"),
        (("--param", "x.k1=nan"), "x.k1"),
        (("--change", "soon:x.k1=1"), "expected T:NAME=VALUE"),
        (("--change", "0.1:x.k1"), "expected NAME=VALUE"),
        (("--change", "0.1:no.such=1"), "no.such"),
        (("--change", "0.1:x.k1=-5"), "x.k1"),
        (("--change", "nan:x.k1=1"), "a change's time must be finite and >= 0"),
        (("--step", "-1"), "step"),
        (("--controller", "bogus"), "unknown controller"),
    ],
)
def test_bad_options(fmu_dir: Path, tmp_path: Path, args: tuple[str, ...], needle: str) -> None:
    out = tmp_path / "out"
    _fails_cleanly(_run(fmu_dir, out, *args), needle)
    assert _files(out) == []


def test_unwritable_output_directory(fmu_dir: Path, tmp_path: Path) -> None:
    blocker = tmp_path / "a_file"
    blocker.write_text("not a directory")
    _fails_cleanly(_run(fmu_dir, blocker / "out"), str(blocker))
    # Root ignores permission bits, so a path through a regular file stands for "unwritable".
    _fails_cleanly(_run(fmu_dir, Path("/proc/quadfmu-out")))


def test_no_partial_result_files(fmu_dir: Path, tmp_path: Path) -> None:
    """A run whose files cannot all be written leaves none: here the figures' names are taken
    by directories, so writing the first figure fails after the CSV was written."""
    out = tmp_path / "out"
    (out / "paper_cgnftsmc_trajectory.png").mkdir(parents=True)
    proc = _cli("run", "--fmu-dir", str(fmu_dir), "--stop", "0.2", "--out", str(out), "--csv",
                cwd=tmp_path)
    _fails_cleanly(proc)
    assert _files(out) == [], _files(out)
    # The same run with nothing in the way writes everything, the JSON last.
    shutil.rmtree(out)
    proc = _cli("run", "--fmu-dir", str(fmu_dir), "--stop", "0.2", "--out", str(out), "--csv",
                cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    names = {p.name for p in _files(out)}
    assert {"paper_cgnftsmc.json", "paper_cgnftsmc.csv", "paper_cgnftsmc_eso.png"} <= names
    assert not any("partial" in n for n in names)
