"""Locating the repository root, the built FMUs and the quadsim binary."""

from __future__ import annotations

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


def default_fmu_dir() -> Path:
    """``target/fmu`` under the repository root."""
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
