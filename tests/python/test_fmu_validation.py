"""Validation of the packaged FMUs in target/fmu (built by ./build-fmu).

Run: ./build-fmu && python -m pytest tests/python/test_fmu_validation.py
Needs: fmpy, fmu-manipulation-toolbox (fmutool), pefile, pytest.
"""

import ctypes
import math
import re
import shutil
import sys
import subprocess
import tempfile
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
MODELS = ["QuadrotorController", "QuadrotorPlant", "QuadrotorScenario", "QuadrotorSensor"]

FMI2_FUNCTIONS = [
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate",
    "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset", "fmi2GetReal",
    "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal", "fmi2SetInteger",
    "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate", "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus",
    "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus",
    # Model Exchange (every model's library exports them; only the plant declares ME).
    "fmi2EnterEventMode", "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep", "fmi2SetTime", "fmi2SetContinuousStates", "fmi2GetDerivatives",
    "fmi2GetEventIndicators", "fmi2GetContinuousStates", "fmi2GetNominalsOfContinuousStates",
]


@pytest.fixture(params=MODELS)
def fmu(request):
    path = FMU_DIR / f"{request.param}.fmu"
    if not path.exists():
        pytest.skip(f"{path} is absent: run ./build-fmu first")
    return request.param, path


def test_archive_layout(fmu):
    model_id, path = fmu
    with zipfile.ZipFile(path) as z:
        assert z.namelist() == [
            "modelDescription.xml",
            f"binaries/linux64/{model_id}.so",
            f"binaries/win64/{model_id}.dll",
            "documentation/index.html",
        ]


def test_committed_model_description_is_packaged(fmu):
    model_id, path = fmu
    with zipfile.ZipFile(path) as z:
        packaged = z.read("modelDescription.xml").decode()
    committed = (ROOT / "modelDescription" / f"{model_id}.xml").read_text()
    # build-fmu stamps the git revision into version and generationTool (test_version.py).
    packaged = re.sub(r'(version="[^"+]*)\+git\.[0-9A-Za-z.-]+"', r'\1"', packaged, count=1)
    packaged = re.sub(r'(generationTool="[^"]*) \(git [0-9A-Za-z.-]+\)"', r'\1"', packaged, count=1)
    assert packaged == committed, "regenerate with `cargo run --bin gen-xml`, then ./build-fmu"


def test_fmpy_validation_reports_no_problems(fmu):
    from fmpy.validation import validate_fmu

    _, path = fmu
    assert validate_fmu(str(path)) == []


def test_fmutool_check_reports_no_error(fmu):
    _, path = fmu
    # fmutool comes with fmu-manipulation-toolbox (requirements.txt): look beside this
    # interpreter first (a venv's bin/ need not be on PATH), then on PATH.
    beside = Path(sys.executable).with_name("fmutool")
    exe = str(beside) if beside.exists() else shutil.which("fmutool")
    assert exe is not None, "fmutool missing: pip install -r requirements.txt"
    with tempfile.TemporaryDirectory() as tmp:
        # fmutool may write next to its working directory; keep that out of the tree.
        proc = subprocess.run(
            [exe, "-input", str(path), "-check"],
            capture_output=True, text=True, timeout=300, cwd=tmp,
        )
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "ERROR" not in out, out
    assert "compliant with FMI-2.0" in out, out
    assert "No semantic error" in out, out


def test_simulates_alone_for_one_second(fmu):
    import fmpy

    model_id, path = fmu
    messages = []

    def logger(component_environment, instance_name, status, category, message):
        messages.append((status, message.decode(errors="replace")))

    result = fmpy.simulate_fmu(
        str(path), stop_time=1.0, step_size=1e-3, output_interval=1e-2, logger=logger,
    )
    assert math.isclose(result["time"][-1], 1.0)
    for name in result.dtype.names:
        values = result[name]
        if values.dtype.kind == "f":
            assert all(math.isfinite(v) for v in values), f"{model_id}.{name} not finite"
    assert not [m for m in messages if m[0] >= 3], messages


def test_quadfmu_logs_after_fmpy_simulate_fmu(fmu):
    """fmpy.simulate_fmu(logger=...) leaves fmpy's process-wide log proxy pointing at callbacks
    it frees; quadfmu re-installs its router before each instantiation (was a segfault)."""
    import gc

    import fmpy
    from quadfmu.sim.fmu import FmuInstance

    _, path = fmu
    fmpy.simulate_fmu(str(path), stop_time=0.01, step_size=1e-3, logger=lambda *args: None)
    gc.collect()
    with FmuInstance(path, "after-simulate", logging_on=True) as inst:
        assert inst.log.messages, "fmi2Instantiate logs with logging on"


def test_dll_exports_every_fmi2_function(fmu):
    import pefile

    model_id, path = fmu
    with zipfile.ZipFile(path) as z:
        data = z.read(f"binaries/win64/{model_id}.dll")
    pe = pefile.PE(data=data)
    assert pe.FILE_HEADER.Machine == pefile.MACHINE_TYPE["IMAGE_FILE_MACHINE_AMD64"]
    exported = {e.name.decode() for e in pe.DIRECTORY_ENTRY_EXPORT.symbols if e.name}
    missing = [f for f in FMI2_FUNCTIONS if f not in exported]
    assert not missing, missing
    # Exactly the 44 functions of the FMI 2.0 C API (CS and ME), as fmpy binds them.
    assert {e for e in exported if e.startswith("fmi2")} == fmi2_functions()
    # The same library is the FMI 3.0 FMUs' x86_64-windows binary: every fmi3* function too.
    assert {e for e in exported if e.startswith("fmi3")} == fmi3_functions()
    extra = sorted(e for e in exported if not e.startswith(("fmi2", "fmi3")))
    assert not extra, f"unexpected exports: {extra}"


def fmi2_functions() -> set[str]:
    """Every fmi2* function of the FMI 2.0 C API, co-simulation and Model Exchange, as fmpy (an
    independent source) binds them."""
    import fmpy.fmi2 as f
    return {a for c in (f._FMU2, f.FMU2Model, f.FMU2Slave) for a in dir(c) if a.startswith("fmi2")}


def fmi3_functions() -> set[str]:
    """Every fmi3* function of the FMI 3.0 C API, as fmpy (an independent source) binds them."""
    import fmpy.fmi3 as f
    return {a for c in (f._FMU3, f.FMU3Model, f.FMU3Slave, f.FMU3ScheduledExecution)
            for a in dir(c) if a.startswith("fmi3")}


def test_so_exports_every_fmi2_function(fmu):
    model_id, path = fmu
    with zipfile.ZipFile(path) as z, tempfile.TemporaryDirectory() as tmp:
        so = Path(tmp) / f"{model_id}.so"
        so.write_bytes(z.read(f"binaries/linux64/{model_id}.so"))
        lib = ctypes.CDLL(str(so))
        missing = [f for f in FMI2_FUNCTIONS if not hasattr(lib, f)]
        assert not missing, missing
        lib.fmi2GetVersion.restype = ctypes.c_char_p
        assert lib.fmi2GetVersion() == b"2.0"


def test_every_fmu_shares_one_binary():
    paths = [FMU_DIR / f"{m}.fmu" for m in MODELS]
    if not all(p.exists() for p in paths):
        pytest.skip("target/fmu/*.fmu absent: run ./build-fmu first")
    for platform, ext in (("linux64", "so"), ("win64", "dll")):
        blobs = []
        for m, p in zip(MODELS, paths):
            with zipfile.ZipFile(p) as z:
                blobs.append(z.read(f"binaries/{platform}/{m}.{ext}"))
        assert all(b == blobs[0] for b in blobs[1:]), platform


def test_every_registered_model_is_packaged():
    """MODELS here = the committed modelDescription/*.xml (one per model in export_fmus!)."""
    committed = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))
    assert committed == sorted(MODELS)
