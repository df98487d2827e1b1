"""``./build-fmu`` on a machine without the win64 cross toolchain (``make paper`` without root).

The mingw-w64 linker is made absent by naming one that does not exist
(``CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER``, which build-fmu checks and cargo would use).
The default (``--platforms all``: ``make fmu``, ``make test``) must then fail saying what to
install; ``--platforms auto`` (``make paper``) builds linux64 only, says so, and the FMUs
(written to a temporary directory, not over target/fmu) are valid and run.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
MODELS = ["QuadrotorController", "QuadrotorPlant", "QuadrotorScenario", "QuadrotorSensor"]
NO_MINGW = "no-such-x86_64-w64-mingw32-gcc"


def _build(*args: str) -> subprocess.CompletedProcess:
    if shutil.which("cargo") is None:
        pytest.skip("cargo not on PATH")
    env = dict(os.environ, CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=NO_MINGW)
    return subprocess.run([str(ROOT / "build-fmu"), *args], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=1800)


def test_default_build_fails_without_mingw_and_says_what_to_install():
    r = _build()
    assert r.returncode == 1, r.stderr
    assert f"cannot build the win64 binary: the mingw-w64 linker {NO_MINGW} is not installed" \
        in r.stderr
    assert "apt-get install gcc-mingw-w64-x86-64" in r.stderr
    assert "./build-fmu --platforms auto" in r.stderr
    assert "Compiling" not in r.stderr, "fails before building anything"


def test_bad_arguments_are_refused():
    for args in (["--platforms", "macos"], ["--frobnicate"]):
        r = _build(*args)
        assert r.returncode == 2, (args, r.stderr)


def test_auto_builds_linux64_only_and_says_why(tmp_path):
    out = tmp_path / "fmu"
    r = _build("--platforms", "auto", "--out", str(out))
    assert r.returncode == 0, r.stderr[-3000:]
    notice = f"win64 skipped: the mingw-w64 linker {NO_MINGW} is not installed"
    assert f"build-fmu: {notice}" in r.stderr
    assert r.stderr.rstrip().endswith(f"build-fmu: built linux64 only ({notice} (Debian: "
                                      "apt-get install gcc-mingw-w64-x86-64, as root))")
    for model in MODELS:
        path = out / f"{model}.fmu"
        with zipfile.ZipFile(path) as z:
            assert z.namelist() == ["modelDescription.xml", f"binaries/linux64/{model}.so",
                                    "documentation/index.html"]
        assert validate_fmu(str(path)) == [], model
        assert f"wrote {path} (linux64 only)" in r.stdout
    result = simulate_fmu(str(out / "QuadrotorPlant.fmu"), stop_time=1.0, output_interval=0.1)
    assert abs(result["z"][-1]) < 1e-9
    assert (out / "QuadrotorLoop.fmu").is_file(), "the container is built from them too"
