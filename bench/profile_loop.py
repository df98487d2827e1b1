#!/usr/bin/env python3
"""Where the time of the fmpy two-FMU loop goes (BENCHMARKS.md), over our FMUs and over the
PythonFMU peer:

* cProfile (``bench/results/cprofile_<pair>.txt``): the Python functions, by own time;
* py-spy (``--native``, when it can attach here): sampled stacks down into the FMU binaries,
  each sample counted where its innermost attributable frame is (``bench/results/pyspy.json``):
  our FMU library, fmpy's Python wrappers, ctypes/libffi, numpy, the loop's own lines, and for
  the peer its model code and the PythonFMU wrapper.

    .venv/bin/python bench/profile_loop.py [--steps 20000]
"""

from __future__ import annotations

import argparse
import cProfile
import collections
import io
import json
import pstats
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pybench  # noqa: E402

OUT = pybench.ROOT / "bench" / "results"


def pair(name: str) -> pybench.Pair:
    if name == "ours":
        return pybench.Pair("ours", pybench.Fmu(pybench.FMU_DIR / "QuadrotorController.fmu"),
                            pybench.Fmu(pybench.FMU_DIR / "QuadrotorPlant.fmu"), pybench.OURS)
    c, p = (pybench.BENCH_FMU_DIR / f for f in ("PeerController.fmu", "PeerPlant.fmu"))
    if not c.is_file():
        c, p = pybench.build_peer(pybench.BENCH_FMU_DIR)
    return pybench.Pair("peer", pybench.Fmu(c), pybench.Fmu(p), pybench.OURS)


def category(frame: str) -> str:
    """Where a sample's innermost frame is (py-spy frames read "function (file:line)")."""
    f = frame.lower()
    if "peercontroller.py" in f or "peerplant.py" in f:
        return "peer model code (Python)"
    if "peercontroller.so" in f or "peerplant.so" in f or "pythonfmu" in f:
        return "PythonFMU wrapper (C++ and Python)"
    if any(k in f for k in ("quadrotorcontroller.so", "quadrotorplant.so", "quadrotor_fmu",
                            "quadcore", "fmi23_export", "libm::")):
        return "our FMU library (Rust)"
    if "fmpy" in f:
        return "fmpy wrappers (Python)"
    if "ctypes" in f or "ffi" in f:
        return "ctypes / libffi"
    if "numpy" in f or "multiarray" in f:
        return "numpy"
    if "pybench.py" in f:
        return "the loop's own lines (Python)"
    if "libm." in f or "libc." in f:
        return "libc / libm"
    return "other (interpreter, ...)"


def pyspy(name: str, steps: int) -> dict | None:
    exe = shutil.which("py-spy") or str(Path(sys.executable).with_name("py-spy"))
    if not Path(exe).exists():
        return None
    raw = Path(tempfile.mkdtemp()) / "raw.txt"
    cmd = [exe, "record", "--native", "--rate", "1000", "--format", "raw", "-o", str(raw), "--",
           sys.executable, __file__, "--child", name, "--steps", str(steps)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0 or not raw.is_file():
        return {"error": (r.stderr or r.stdout).strip()[-500:]}
    totals: collections.Counter[str] = collections.Counter()
    in_loop = 0
    for line in raw.read_text().splitlines():
        stack, _, count = line.rpartition(" ")
        frames = stack.split(";")
        if not any("fmpy_loop" in f for f in frames):
            continue  # set-up, imports: not the loop
        n = int(count)
        in_loop += n
        # the innermost frame that can be attributed (interpreter internals count for the
        # Python code that called them)
        where = next((c for c in map(category, reversed(frames)) if not c.startswith("other")),
                     "other (interpreter, ...)")
        totals[where] += n
    shutil.rmtree(raw.parent, ignore_errors=True)
    return {"samples_in_loop": in_loop,
            "share": {k: v / in_loop for k, v in totals.most_common()} if in_loop else {}}


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=20_000)
    parser.add_argument("--child", default=None, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:  # the process py-spy samples
        pair(args.child).run(args.steps)
        return 0
    OUT.mkdir(parents=True, exist_ok=True)
    summary = {}
    for name, steps in (("ours", args.steps), ("peer", max(1, args.steps // 10))):
        p = pair(name)
        pybench.paper_profiles(steps)  # sampled from the scenario FMU outside the profile
        prof = cProfile.Profile()
        prof.enable()
        p.run(steps)
        prof.disable()
        s = io.StringIO()
        pstats.Stats(prof, stream=s).sort_stats("tottime").print_stats(18)
        path = OUT / f"cprofile_{name}.txt"
        path.write_text(f"cProfile of the fmpy loop over {name}, {steps} steps\n" + s.getvalue())
        print(f"wrote {path}")
        summary[name] = {"steps": 5 * steps, "pyspy": pyspy(name, 5 * steps)}
    path = OUT / "pyspy.json"
    path.write_text(json.dumps(summary, indent=1) + "\n")
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    pybench.exit_skipping_library_destructors(main())
