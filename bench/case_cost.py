#!/usr/bin/env python3
"""What one tuning case costs through ``QuadrotorLoop.fmu``: the protocol-2 tuner's seven
training cases (``quadfmu.tuning.protocol2.training_cases``, 40 s at 1 ms, the paper vehicle's
nominal plant) as one ``quadfmu.tuning.sweep.CaseBatch``, run ``--rounds`` times with the FMUs'
defaults (a batch's first run also instantiates; the later ones are what a candidate costs).

Prints the CPU time per case of each round (``time.process_time``, stderr) and, with
``--metrics``, writes every case's metrics of every round as ``repr`` of the floats (to compare
two builds bit for bit). Instructions, which the machine's load does not move, by valgrind (the
guest has no hardware counters for ``perf stat``): the difference of two runs that differ by one
round, divided by the seven cases::

    valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null \\
        .venv/bin/python bench/case_cost.py --rounds R      # "I refs", R = 1 and 2

    .venv/bin/python bench/case_cost.py [--fmu target/fmu/QuadrotorLoop.fmu] [--rounds 2]
        [--stop 40] [--metrics out.json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from quadfmu.tuning import protocol2
from quadfmu.paths import default_fmu_dir
from quadfmu.tuning.sweep import CaseBatch

#: The paper vehicle's nominal plant (``vehicles/paper.json``).
PAPER_PLANT = {"m": 2.0, "Ix": 1.25, "Iy": 1.25, "Iz": 2.5}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", type=Path, default=default_fmu_dir() / "QuadrotorLoop.fmu")
    parser.add_argument("--rounds", type=int, default=2, help="batch runs (0: set-up only)")
    parser.add_argument("--stop", type=float, default=40.0, help="horizon of every case, s")
    parser.add_argument("--metrics", type=Path, help="write every round's metrics (repr) here")
    args = parser.parse_args(argv)
    cases = protocol2.training_cases(args.stop, PAPER_PLANT, ())
    batch = CaseBatch(args.fmu, cases)
    rounds = []
    try:
        for r in range(args.rounds):
            t0 = time.process_time()
            out = batch.run({})
            cpu = time.process_time() - t0
            print(f"round {r + 1}: {cpu / len(cases) * 1e3:.1f} ms CPU per case", file=sys.stderr)
            rounds.append({c["case"]: {"error": c["error"],
                                       "metrics": {k: repr(v) for k, v in (c["metrics"] or {}).items()}}
                           for c in out["cases"]})
    finally:
        batch.close()
    if args.metrics:
        args.metrics.write_text(json.dumps(rounds, indent=1, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
