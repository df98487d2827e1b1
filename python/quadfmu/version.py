"""The project version and source revision: ``python -m quadfmu --version``.

The version is the installed distribution's (``python/pyproject.toml``, the same number as the
Cargo workspace's); the revision is the git commit of the checkout the package runs from (short
hash, ``-dirty`` when tracked files differ from it), as ``./build-fmu`` stamps it into the FMUs'
``modelDescription.xml``. An installed wheel is no checkout: it reads a ``_revision.txt`` shipped
beside this module if there is one, else says the revision is unknown.
"""

from __future__ import annotations

import re
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from importlib import metadata
from pathlib import Path

from . import __version__

#: This package's directory (a module attribute, so tests can point it elsewhere).
PACKAGE_DIR = Path(__file__).resolve().parent

#: What a revision may look like (what build-fmu writes and the FMU packager accepts).
REVISION_PATTERN = re.compile(r"[0-9A-Za-z.-]{1,64}")


def project_version() -> str:
    """The installed ``quadfmu`` version, else the source's ``__version__``."""
    try:
        return metadata.version("quadfmu")
    except metadata.PackageNotFoundError:
        return __version__


def _checkout_root() -> Path | None:
    """The repository root when this package is its ``python/quadfmu`` (an editable install or a
    source tree), else None (a wheel in site-packages, even inside a repository's .venv)."""
    root = PACKAGE_DIR.parent.parent
    if PACKAGE_DIR == root / "python" / "quadfmu" and (root / "Cargo.toml").is_file() \
            and (root / ".git").exists():
        return root
    return None


def _git(root: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True,
                          timeout=10, check=False)


def git_revision() -> str | None:
    """The source revision: git's short commit of the checkout (``-dirty`` when tracked files
    differ from it), else a shipped ``_revision.txt``, else None."""
    root = _checkout_root()
    if root is not None:
        try:
            head = _git(root, "rev-parse", "--short=12", "HEAD")
            if head.returncode == 0 and REVISION_PATTERN.fullmatch(head.stdout.strip()):
                dirty = _git(root, "diff", "--quiet", "HEAD", "--").returncode == 1
                return head.stdout.strip() + ("-dirty" if dirty else "")
        except (OSError, subprocess.SubprocessError):
            pass  # no git on PATH, or it hung: fall through
    shipped = PACKAGE_DIR / "_revision.txt"
    if shipped.is_file():
        text = shipped.read_text().strip()
        if REVISION_PATTERN.fullmatch(text):
            return text
    return None


def fmu_provenance(path: Path) -> tuple[str, str] | None:
    """``(version, generationTool)`` of an FMU's modelDescription.xml, None if unreadable."""
    try:
        with zipfile.ZipFile(path) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
    except (OSError, KeyError, zipfile.BadZipFile, ET.ParseError):
        return None
    return root.get("version", "?"), root.get("generationTool", "?")


def version_text(fmu_dir: Path | None = None) -> str:
    """What ``--version`` prints: the package's version and revision, then the version and
    generation tool of each FMU found in ``fmu_dir`` (default: where the CLI looks)."""
    revision = git_revision()
    lines = [f"quadfmu {project_version()} "
             + (f"(git {revision})" if revision else "(git revision unknown)")]
    if fmu_dir is None:
        from .paths import default_fmu_dir

        fmu_dir = default_fmu_dir()
    from .names import CONTROLLER_FMU, PLANT_FMU, SCENARIO_FMU

    found = False
    for name in (CONTROLLER_FMU, PLANT_FMU, SCENARIO_FMU):
        info = fmu_provenance(Path(fmu_dir) / f"{name}.fmu")
        if info is not None:
            found = True
            lines.append(f"{name}.fmu: version {info[0]}, generationTool {info[1]}")
    if not found:
        lines.append(f"no FMUs in {fmu_dir}")
    return "\n".join(lines)
