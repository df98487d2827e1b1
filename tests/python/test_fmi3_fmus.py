"""The packaged FMI 3.0 FMUs, <dir>/fmi3/<id>.fmu (built by ./build-fmu beside the FMI 2.0 ones
in <dir>, default target/fmu; ``QUADFMU_FMU_DIR`` overrides it, as for the other FMU tests).

Their description and archive only: fmpy validates them, they carry the binaries the FMI 2.0 FMU
of the same build carries (at FMI 3.0's platform tuples, plus aarch64-linux when built) and
declare the same variables as it, plus the independent variable ``time``. Simulating them needs
the library's fmi3* C API (not tested here).

Run: ./build-fmu && python -m pytest tests/python/test_fmi3_fmus.py
Needs: fmpy, pytest.
"""

from __future__ import annotations

import os
import re
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("QUADFMU_FMU_DIR", ROOT / "target" / "fmu"))
MODELS = ["QuadrotorController", "QuadrotorPlant", "QuadrotorScenario", "QuadrotorSensor"]
# FMI 3.0 platform tuple -> the FMI 2.0 one of the same binary (None: FMI 2.0 has none).
PLATFORMS = {"x86_64-linux": "linux64", "x86_64-windows": "win64", "aarch64-linux": None}
EM_AARCH64, EM_X86_64 = 183, 62  # ELF e_machine


@pytest.fixture(params=MODELS)
def fmus(request):
    """(model identifier, FMI 3.0 FMU, FMI 2.0 FMU of the same build)."""
    fmu3 = FMU_DIR / "fmi3" / f"{request.param}.fmu"
    fmu2 = FMU_DIR / f"{request.param}.fmu"
    if not fmu3.exists() or not fmu2.exists():
        pytest.skip(f"{fmu3} or {fmu2} is absent: run ./build-fmu first")
    return request.param, fmu3, fmu2


def _binary_name(platform: str, model_id: str) -> str:
    """The path of the binary for ``platform`` (an FMI 3.0 tuple or an FMI 2.0 platform)."""
    ext = "dll" if platform in ("x86_64-windows", "win64") else "so"
    return f"binaries/{platform}/{model_id}.{ext}"


def _elf_machine(data: bytes) -> int:
    assert data[:4] == b"\x7fELF", "not an ELF file"
    return int.from_bytes(data[18:20], "little")


def test_fmpy_validation_reports_no_problems(fmus):
    from fmpy.validation import validate_fmu

    _, fmu3, _ = fmus
    assert validate_fmu(str(fmu3)) == []


def test_archive_carries_the_fmi2_binaries_at_fmi3_platforms(fmus):
    model_id, fmu3, fmu2 = fmus
    with zipfile.ZipFile(fmu3) as z3, zipfile.ZipFile(fmu2) as z2:
        names = z3.namelist()
        binaries = [n for n in names if n.startswith("binaries/")]
        built = [t for t in PLATFORMS if _binary_name(t, model_id) in binaries]
        # The fixed archive order, nothing else, x86_64-linux always.
        assert names == ["modelDescription.xml", *(_binary_name(t, model_id) for t in built),
                         "documentation/index.html"]
        assert "x86_64-linux" in built
        for tuple_, fmi2 in PLATFORMS.items():
            if fmi2 is None:
                continue
            fmi2_name = _binary_name(fmi2, model_id)
            in_fmi2 = fmi2_name in z2.namelist()
            assert (tuple_ in built) == in_fmi2, f"{tuple_} vs FMI 2.0 {fmi2}"
            if in_fmi2:
                assert z3.read(_binary_name(tuple_, model_id)) == z2.read(fmi2_name), tuple_
        assert _elf_machine(z3.read(_binary_name("x86_64-linux", model_id))) == EM_X86_64
        if "aarch64-linux" in built:
            assert _elf_machine(z3.read(_binary_name("aarch64-linux", model_id))) == EM_AARCH64
        assert z3.read("documentation/index.html") == z2.read("documentation/index.html")


def test_committed_model_description_is_packaged(fmus):
    model_id, fmu3, _ = fmus
    with zipfile.ZipFile(fmu3) as z:
        packaged = z.read("modelDescription.xml").decode()
    committed = (ROOT / "modelDescription" / "fmi3" / f"{model_id}.xml").read_text()
    # build-fmu stamps the git revision into version and generationTool (test_version.py).
    packaged = re.sub(r'(version="[^"+]*)\+git\.[0-9A-Za-z.-]+"', r'\1"', packaged, count=1)
    packaged = re.sub(r'(generationTool="[^"]*) \(git [0-9A-Za-z.-]+\)"', r'\1"', packaged, count=1)
    assert packaged == committed, "regenerate with `cargo run --bin gen-xml`, then ./build-fmu"


def test_same_variables_as_fmi2_plus_time(fmus):
    from fmpy import read_model_description

    _, fmu3, fmu2 = fmus
    md3 = read_model_description(str(fmu3))
    md2 = read_model_description(str(fmu2))
    assert md3.fmiVersion == "3.0"
    assert md3.instantiationToken == md2.guid
    assert md3.coSimulation.modelIdentifier == md2.coSimulation.modelIdentifier
    time, *rest = md3.modelVariables
    n = len(md2.modelVariables)
    assert (time.name, time.type, time.causality, time.variability, unit(time), time.start) == \
        ("time", "Float64", "independent", "continuous", "s", None)
    assert time.valueReference == n, "the first value reference after the table's"
    assert [v for v in md3.modelVariables if v.causality == "independent"] == [time]
    fmi3_type = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}

    def described(v, type_):
        return (v.name, v.valueReference, v.causality, v.variability, v.initial, unit(v), type_,
                v.start)

    assert [described(v, v.type) for v in rest] == \
        [described(v, fmi3_type[v.type]) for v in md2.modelVariables]
    assert {u.name for u in md3.unitDefinitions} == {u.name for u in md2.unitDefinitions} | {"s"}
    # FMI 3.0's units come through one Float64Type per unit (the form rust-fmi's importer reads).
    assert all(v.unit is None for v in md3.modelVariables)
    assert {(t.name, t.unit) for t in md3.typeDefinitions} == \
        {(u.name, u.name) for u in md3.unitDefinitions}


def unit(v):
    """A variable's unit: its own, else its declared type's (FMI 3.0 FMUs: the latter)."""
    return v.unit if v.unit is not None else getattr(v.declaredType, "unit", None)


def test_model_structure_is_fmi2s_in_value_references(fmus):
    from fmpy import read_model_description

    _, fmu3, fmu2 = fmus
    md3 = read_model_description(str(fmu3))
    md2 = read_model_description(str(fmu2))

    def unknowns(md):
        return [[(u.variable.name, [d.name for d in u.dependencies]) for u in lst]
                for lst in (md.outputs, md.initialUnknowns)]

    assert unknowns(md3) == unknowns(md2)
    for u in md3.outputs + md3.initialUnknowns:
        assert u.dependenciesKind == ["dependent"] * len(u.dependencies)
