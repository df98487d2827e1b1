"""``make dist``: the quadfmu wheel with its data, and the FMUs, the SSP and the .ssv sets, with
their checksums, in one directory.

    python scripts/build_dist.py [--out dist] [--fmu-dir target/fmu]

The wheel carries, as package data under ``quadfmu/data/``: the FMUs (``fmu/*.fmu``), the gains
sets (``tuning/**``: .json and .ssv) and the vehicle presets (``vehicles/*.json``), so an installed
quadfmu runs from any directory (quadfmu.paths finds them with importlib.resources). It is built
from a copy of ``python/`` in a temporary directory (the checkout is left as it is) with
``pip wheel --no-deps --no-build-isolation``: no network. Beside it in ``--out``: the FMUs, the
SSP, ``tuning/**/*.ssv`` and ``SHA256SUMS`` (``sha256sum -c SHA256SUMS`` checks them all).
"""

from __future__ import annotations

import argparse
import hashlib
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FMUS = ("QuadrotorController", "QuadrotorPlant", "QuadrotorScenario", "QuadrotorSensor",
        "QuadrotorLoop")
SSP = "QuadrotorLoop.ssp"


def _copy_data(data: Path, fmu_dir: Path) -> None:
    (data / "fmu").mkdir(parents=True)
    for name in FMUS:
        src = fmu_dir / f"{name}.fmu"
        if not src.is_file():
            if name == "QuadrotorLoop":  # the tuner's container: optional for the loop
                continue
            raise SystemExit(f"build_dist: missing {src}; run ./build-fmu first")
        shutil.copy2(src, data / "fmu" / src.name)
    shutil.copytree(ROOT / "tuning", data / "tuning")
    shutil.copytree(ROOT / "vehicles", data / "vehicles",
                    ignore=shutil.ignore_patterns("*.md"))
    (data / "__init__.py").touch()  # a package, so setuptools ships it as package data


def build_wheel(out: Path, fmu_dir: Path) -> Path:
    """Build the wheel into ``out``; return its path."""
    with tempfile.TemporaryDirectory(prefix="quadfmu-dist-") as tmp:
        src = Path(tmp) / "python"
        shutil.copytree(ROOT / "python", src,
                        ignore=shutil.ignore_patterns("__pycache__", "*.egg-info", "build",
                                                      "data"))
        _copy_data(src / "quadfmu" / "data", fmu_dir)
        for name in ("LICENSE-MIT", "LICENSE-APACHE"):
            if (ROOT / name).is_file():
                shutil.copy2(ROOT / name, src / name)
        before = set(out.glob("quadfmu-*.whl"))
        for old in before:
            old.unlink()
        subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                        "--no-build-isolation", "--wheel-dir", str(out), str(src)], check=True)
    wheels = sorted(out.glob("quadfmu-*.whl"))
    if len(wheels) != 1:
        raise SystemExit(f"build_dist: expected one wheel in {out}, found {wheels}")
    return wheels[0]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "dist")
    parser.add_argument("--fmu-dir", type=Path, default=ROOT / "target" / "fmu")
    args = parser.parse_args(argv)
    out: Path = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    wheel = build_wheel(out, args.fmu_dir)
    files = [wheel]
    for name in FMUS:
        src = args.fmu_dir / f"{name}.fmu"
        if src.is_file():
            files.append(Path(shutil.copy2(src, out / src.name)))
    if (args.fmu_dir / SSP).is_file():
        files.append(Path(shutil.copy2(args.fmu_dir / SSP, out / SSP)))
    for ssv in sorted((ROOT / "tuning").rglob("*.ssv")):
        dest = out / ssv.relative_to(ROOT)
        dest.parent.mkdir(parents=True, exist_ok=True)
        files.append(Path(shutil.copy2(ssv, dest)))
    lines = [f"{hashlib.sha256(f.read_bytes()).hexdigest()}  {f.relative_to(out)}"
             for f in sorted(files)]
    (out / "SHA256SUMS").write_text("\n".join(lines) + "\n")
    print(f"wrote {wheel.name} and {len(files) - 1} files with their checksums (SHA256SUMS) "
          f"to {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
