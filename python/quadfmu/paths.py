"""Locating the repository root, the built FMUs, the shipped data and the quadsim binary.

Where quadfmu finds its files, first match wins:

* FMUs: ``fmu_dir=`` / ``--fmu-dir``; the environment variable ``QUADFMU_FMU_DIR``; in a source
  checkout (the package under ``<repo>/python``), ``<repo>/target/fmu`` (``./build-fmu``);
  else the FMUs the wheel carries (``quadfmu/data/fmu``, through ``importlib.resources``).
* Gains sets (``tuning/``) and vehicle presets (``vehicles/``): the checkout's, else the
  wheel's copies (``quadfmu/data/tuning``, ``quadfmu/data/vehicles``).
* Results: ``results/`` under the checkout's root, else under the current directory.
"""

from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

from .names import CONTROLLER_FMU, PLANT_FMU, SCENARIO_FMU, SENSOR_FMU


def _looks_like_root(path: Path) -> bool:
    """A directory holding the workspace Cargo.toml and the python package."""
    return (path / "Cargo.toml").is_file() and (path / "python").is_dir()


def repo_root(start: Path | None = None) -> Path:
    """The repository root: found from this package's location, else upward from ``start``/cwd."""
    here = Path(__file__).resolve().parent
    for candidate in (here.parent.parent, *here.parents):
        if _looks_like_root(candidate):
            return candidate
    origin = (start or Path.cwd()).resolve()
    for candidate in (origin, *origin.parents):
        if _looks_like_root(candidate):
            return candidate
    return origin


#: The environment variable that names the directory of the FMUs (over the default).
FMU_DIR_ENV = "QUADFMU_FMU_DIR"


def source_root() -> Path | None:
    """The repository root when this package is the checkout's (``<repo>/python/quadfmu``),
    None when it is installed (a wheel in site-packages)."""
    root = Path(__file__).resolve().parent.parent.parent
    return root if _looks_like_root(root) else None


def package_data(*parts: str) -> Path:
    """A path in the data the wheel carries (``quadfmu/data/...``; may not exist)."""
    return Path(str(resources.files("quadfmu").joinpath("data", *parts)))


def data_path(*parts: str) -> Path:
    """A shipped data file or directory (``tuning``, ``vehicles``, ...): the checkout's, else
    the wheel's copy."""
    root = source_root()
    if root is not None:
        return root.joinpath(*parts)
    return package_data(*parts)


def results_root() -> Path:
    """Where results go by default: the checkout's root, else the current directory (each
    command writes under ``<this>/results``)."""
    return source_root() or Path.cwd()


def default_fmu_dir() -> Path:
    """``$QUADFMU_FMU_DIR``, else the checkout's ``target/fmu``, else the wheel's FMUs."""
    env = os.environ.get(FMU_DIR_ENV)
    if env:
        return Path(env)
    root = source_root()
    if root is not None:
        return root / "target" / "fmu"
    shipped = package_data("fmu")
    if shipped.is_dir():
        return shipped
    return repo_root() / "target" / "fmu"


def fmu_paths(fmu_dir: Path) -> tuple[Path, Path]:
    """Paths of (QuadrotorController.fmu, QuadrotorPlant.fmu) in ``fmu_dir``."""
    fmu_dir = Path(fmu_dir)
    return fmu_dir / f"{CONTROLLER_FMU}.fmu", fmu_dir / f"{PLANT_FMU}.fmu"


def scenario_fmu_path(fmu_dir: Path) -> Path:
    """Path of QuadrotorScenario.fmu in ``fmu_dir``."""
    return Path(fmu_dir) / f"{SCENARIO_FMU}.fmu"


def sensor_fmu_path(fmu_dir: Path) -> Path:
    """Path of QuadrotorSensor.fmu in ``fmu_dir``."""
    return Path(fmu_dir) / f"{SENSOR_FMU}.fmu"


def all_fmu_paths(fmu_dir: Path) -> tuple[Path, Path, Path, Path]:
    """Paths of every shipped FMU: (controller, plant, scenario, sensor)."""
    return (*fmu_paths(fmu_dir), scenario_fmu_path(fmu_dir), sensor_fmu_path(fmu_dir))


def fmus_present(fmu_dir: Path) -> bool:
    """True when the loop's four FMUs (controller, plant, scenario, sensor) exist in ``fmu_dir``."""
    return all(p.is_file() for p in all_fmu_paths(fmu_dir))


def default_quadsim() -> Path:
    """``target/release/quadsim`` under the repository root."""
    return repo_root() / "target" / "release" / "quadsim"
