"""``python -m quadfmu --version`` and the FMUs' ``version`` / ``generationTool``: the project
version and the git revision, the committed modelDescription/*.xml with the version only."""

import re
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

import quadfmu
from quadfmu import version

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
MODELS = ["QuadrotorController", "QuadrotorPlant", "QuadrotorScenario"]
CARGO_VERSION = tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["package"]["version"]


def _git(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True)


def _root_attributes(xml: str) -> dict[str, str]:
    root = re.search(r"<fmiModelDescription\b[^>]*>", xml).group(0)
    return dict(re.findall(r'\s([A-Za-z]+)="([^"]*)"', root))


def test_one_project_version():
    pyproject = tomllib.loads((ROOT / "python" / "pyproject.toml").read_text())
    assert pyproject["project"]["version"] == CARGO_VERSION == quadfmu.__version__
    assert version.project_version() == CARGO_VERSION


def test_cli_version_prints_version_and_git_revision():
    if _git("rev-parse", "HEAD").returncode != 0:
        pytest.skip("not a git checkout")
    r = subprocess.run([sys.executable, "-m", "quadfmu", "--version"], capture_output=True,
                       text=True, cwd=ROOT, timeout=60)
    assert r.returncode == 0, r.stderr
    head = _git("rev-parse", "--short=12", "HEAD").stdout.strip()
    dirty = "-dirty" if _git("diff", "--quiet", "HEAD", "--").returncode else ""
    lines = r.stdout.splitlines()
    assert lines[0] == f"quadfmu {CARGO_VERSION} (git {head}{dirty})"
    assert r.stderr == ""


def test_revision_falls_back_outside_a_checkout(monkeypatch, tmp_path):
    """An installed wheel: no checkout around the package; a shipped _revision.txt if any."""
    monkeypatch.setattr(version, "PACKAGE_DIR", tmp_path / "site-packages" / "quadfmu")
    version.PACKAGE_DIR.mkdir(parents=True)
    assert version.git_revision() is None
    text = version.version_text(fmu_dir=tmp_path)
    assert text.splitlines() == [f"quadfmu {CARGO_VERSION} (git revision unknown)",
                                 f"no FMUs in {tmp_path}"]
    (version.PACKAGE_DIR / "_revision.txt").write_text("0123abcd4567\n")
    assert version.git_revision() == "0123abcd4567"
    (version.PACKAGE_DIR / "_revision.txt").write_text("not a revision; rm -rf\n")
    assert version.git_revision() is None


def test_committed_model_descriptions_carry_the_version_only():
    """The golden XML must not change with every commit: no revision in it."""
    for model in MODELS:
        attrs = _root_attributes((ROOT / "modelDescription" / f"{model}.xml").read_text())
        assert attrs["version"] == CARGO_VERSION
        assert attrs["generationTool"] == f"quadrotor-fmu {CARGO_VERSION}"


@pytest.mark.parametrize("model", MODELS)
def test_packaged_fmus_carry_version_and_revision(model):
    path = FMU_DIR / f"{model}.fmu"
    if not path.exists():
        pytest.skip(f"{path} is absent: run ./build-fmu first")
    if _git("rev-parse", "HEAD").returncode != 0:
        pytest.skip("not a git checkout: build-fmu stamps no revision")
    with zipfile.ZipFile(path) as z:
        packaged = z.read("modelDescription.xml").decode()
    attrs = _root_attributes(packaged)
    m = re.fullmatch(re.escape(CARGO_VERSION) + r"\+git\.([0-9a-f]{12})(-dirty)?", attrs["version"])
    assert m, attrs["version"]
    revision = m.group(1) + (m.group(2) or "")
    assert _git("cat-file", "-e", f"{m.group(1)}^{{commit}}").returncode == 0, \
        f"{revision} is not a commit of this repository"
    assert attrs["generationTool"] == f"quadrotor-fmu {CARGO_VERSION} (git {revision})"
    # Everything else is the committed XML.
    committed = (ROOT / "modelDescription" / f"{model}.xml").read_text()
    assert packaged == committed.replace(
        f'version="{CARGO_VERSION}"', f'version="{attrs["version"]}"', 1).replace(
        f'generationTool="quadrotor-fmu {CARGO_VERSION}"',
        f'generationTool="{attrs["generationTool"]}"', 1)
    assert f"{model}.fmu: version {attrs['version']}, generationTool {attrs['generationTool']}" \
        in version.version_text(fmu_dir=FMU_DIR).splitlines()
