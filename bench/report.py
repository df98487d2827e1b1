#!/usr/bin/env python3
"""Collect the benchmark figures of ``make bench`` (BENCHMARKS.md) and draw them.

Reads the criterion rounds (``target/criterion/**/round<N>/estimates.json``: the median of each
round, then the median over rounds), ``bench/results/python.json`` (bench/pybench.py) and
``bench/results/instructions.json`` (bench/instructions.sh), and the same for the "before" build
when bench/baseline.sh made one (``target/bench/baseline/criterion``,
``bench/results/python_before.json``); writes ``bench/results/native.json`` (and
``native_before.json``), ``bench/results/summary.json``, ``bench/results/summary.md`` (the
tables, each figure against its target, before and after side by side) and
``docs/img/bench_*.png``.

    .venv/bin/python bench/report.py [--criterion target/criterion] [--python bench/results/python.json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results"
IMG = ROOT / "docs" / "img"

TARGETS = {
    "fmi_layer": 1.5,  # FMI layer / bare core, natively (at most)
    "fmpy_floor": 1.08,  # fmpy loop over our FMUs / over Passthrough (at most; issue 18)
    "paper_run": 3.0,  # one paper run through the FMUs / pure-Rust loop (at most)
    "peer": 7.0,  # PythonFMU peer / ours in the fmpy loop (at least)
    "core_loop_ms": 30.0,  # quadcore's 40 s paper loop, ms (at most; issue 18)
    "tuner": 30.0,  # paper-length cases/s through the loop FMU on 2 Dask workers (at least)
}


def native(criterion: Path) -> dict[str, Any]:
    """{benchmark id: {'rounds': [median ns per round], 'median_ns': median over rounds}}."""
    found: dict[str, list[float]] = {}
    for est in sorted(criterion.glob("**/round*/estimates.json")):
        meta = est.parent / "benchmark.json"
        if not meta.is_file():
            continue
        full_id = json.loads(meta.read_text())["full_id"]
        found.setdefault(full_id, []).append(json.loads(est.read_text())["median"]["point_estimate"])
    return {k: {"rounds": v, "median_ns": statistics.median(v)} for k, v in sorted(found.items())}


def ratio(a: float | None, b: float | None) -> float | None:
    return None if a is None or b is None or b == 0 else a / b


def verdict(value: float | None, target: float, at_most: bool) -> str:
    if value is None:
        return "not measured"
    ok = value <= target if at_most else value >= target
    if ok:
        return "met"
    miss = value / target - 1 if at_most else target / value - 1
    return f"missed by {100 * miss:.0f} %"


def round_ratio(nat: dict[str, Any], a: str | list[str], b: str | list[str]) -> float | None:
    """Median over the criterion rounds of (sum of a) / (sum of b) within each round: benchmarks
    of one round ran minutes apart at most, so a ratio within a round sees a similar load."""
    a, b = ([a] if isinstance(a, str) else a), ([b] if isinstance(b, str) else b)
    if not all(k in nat for k in a + b):
        return None
    rounds = min(len(nat[k]["rounds"]) for k in a + b)
    return statistics.median(sum(nat[k]["rounds"][r] for k in a) / sum(nat[k]["rounds"][r] for k in b)
                             for r in range(rounds))


def summarise(nat: dict[str, Any], py: dict[str, Any] | None) -> dict[str, Any]:
    ns = {k: v["median_ns"] for k, v in nat.items()}
    s: dict[str, Any] = {"native": {}, "python": {}, "targets": {}}
    laws = ("cgnftsmc", "nftsmc", "pdeso", "pid")
    s["native"]["controller_step"] = {
        law: {"core_ns": ns.get(f"controller_step/core/{law}"), "fmi_ns": ns.get(f"controller_step/fmi/{law}"),
              "ratio": round_ratio(nat, f"controller_step/fmi/{law}", f"controller_step/core/{law}")}
        for law in laws}
    s["native"]["plant_step"] = {"core_ns": ns.get("plant_step/core"), "fmi_ns": ns.get("plant_step/fmi"),
                                 "ratio": round_ratio(nat, "plant_step/fmi", "plant_step/core")}
    s["native"]["plant_substeps"] = [
        {"substeps": n, "core_ns": ns.get(f"plant_substeps/core/{n}"), "fmi_ns": ns.get(f"plant_substeps/fmi/{n}")}
        for n in (1, 2, 4, 8, 16, 32, 64) if f"plant_substeps/core/{n}" in ns]
    loop = {k.split("/", 1)[1]: v / 1e9 for k, v in ns.items() if k.startswith("paper_loop/")}
    s["native"]["paper_loop_s"] = loop
    s["native"]["parallel"] = [
        {"threads": t, "wall_s": ns[f"parallel_paper_loops/{t}"] / 1e9,
         "runs_per_s": t / (ns[f"parallel_paper_loops/{t}"] / 1e9)}
        for t in (1, 2, 4) if f"parallel_paper_loops/{t}" in ns]
    t = s["targets"]
    t["fmi_layer_step"] = {"value": round_ratio(nat, ["controller_step/fmi/cgnftsmc", "plant_step/fmi"],
                                                ["controller_step/core/cgnftsmc", "plant_step/core"]),
                           "target": TARGETS["fmi_layer"],
                           "what": "controller (CGNFTSMC) + plant step through the fmi2 C API / quadcore"}
    t["fmi_layer_plant"] = {"value": s["native"]["plant_step"]["ratio"], "target": TARGETS["fmi_layer"],
                            "what": "plant step alone (RK4, 1 sub-step) through the fmi2 C API / quadcore"}
    core_ms = ns.get("paper_loop/core")
    t["core_loop_ms"] = {"value": None if core_ms is None else core_ms / 1e6, "target": TARGETS["core_loop_ms"],
                         "unit": " ms", "what": "quadcore's 40 s paper loop (h = 1 ms), no FMI"}
    t["fmi_layer_loop"] = {"value": round_ratio(nat, "paper_loop/fmi_2fmu", "paper_loop/core"),
                           "target": TARGETS["fmi_layer"],
                           "what": "40 s paper loop, two FMUs through the C API / the same loop on quadcore"}
    if py and "loop" in py:
        r = py["loop"]["routes"]
        get = lambda name, key="total": (r.get(name) or {}).get(key, {}).get("median") if key != "per_step_us" else (r.get(name) or {}).get(key)  # noqa: E731
        ours, floor, peer = (get(f"fmpy loop: {n}", "per_step_us") for n in ("ours", "floor", "peer"))
        container = get("container (fmpy, one doStep)")
        quadsim = get("quadsim (pure Rust, process)")
        s["python"]["loop"] = {name: {"total_s": v["total"]["median"], "per_step_us": v.get("per_step_us"),
                                      "setup_s": (v.get("setup") or {}).get("median")}
                               for name, v in r.items()}
        t["fmpy_floor"] = {"value": ratio(ours, floor), "target": TARGETS["fmpy_floor"],
                           "what": "fmpy loop per step: our FMUs / Passthrough floor"}
        ours3, floor3 = (get(f"fmpy loop: {n}, 3 FMUs", "per_step_us") for n in ("ours", "floor"))
        t["fmpy_floor_3fmu"] = {"value": ratio(ours3, floor3), "target": TARGETS["fmpy_floor"],
                                "what": "fmpy three-FMU loop per step (the package's route): our "
                                        "FMUs / three Passthrough floors"}
        t["paper_run_container"] = {"value": ratio(container, quadsim), "target": TARGETS["paper_run"],
                                    "what": "one 40 s paper run: QuadrotorLoop.fmu stepped by fmpy / quadsim"}
        t["paper_run_fmpy"] = {"value": ratio(get("fmpy loop: ours", "loop") and
                                              (get("fmpy loop: ours", "loop") + get("fmpy loop: ours", "setup")), quadsim),
                               "target": TARGETS["paper_run"],
                               "what": "one 40 s paper run: the two-FMU fmpy loop (set-up included) / quadsim"}
        t["paper_run_native"] = {"value": round_ratio(nat, "paper_loop/fmi_3fmu", "paper_loop/quadsim"),
                             "target": TARGETS["paper_run"],
                                 "what": "one 40 s paper run: three FMUs through the C API (Rust master) / quadcore::sim"}
        t["peer"] = {"value": ratio(peer, ours), "target": TARGETS["peer"], "at_least": True,
                     "what": "fmpy loop per step: PythonFMU peer / our FMUs"}
    if py:
        for key in ("steps", "substeps", "dask", "tuner"):
            if key in py:
                s["python"][key] = py[key]
        batch = [p for p in py.get("tuner", {}).get("points", [])
                 if p["workers"] == 2 and p["variant"] != "case per task"]
        if batch:
            t["tuner_throughput"] = {"value": batch[0]["median"], "target": TARGETS["tuner"],
                                     "at_least": True, "unit": " /s",
                                     "what": "tuner: paper-length cases/s through QuadrotorLoop.fmu "
                                             f"on 2 Dask workers, {batch[0]['variant']}"}
        s["machine"] = {"before": py.get("machine_before"), "after": py.get("machine_after")}
    for v in t.values():
        v["verdict"] = verdict(v["value"], v["target"], not v.get("at_least"))
    return s


def fmt(x: float | None, digits: int = 3) -> str:
    return "–" if x is None else f"{x:.{digits}g}"


def markdown(s: dict[str, Any], before: dict[str, Any] | None = None,
             instructions: dict[str, Any] | None = None) -> str:
    out = ["# Benchmark figures (generated by bench/report.py; see BENCHMARKS.md)", ""]
    if before:
        out += ["## Targets, before and after (the same run: bench/baseline.sh's build of "
                f"{s.get('baseline', 'the baseline')}, then this tree, round by round)", "",
                "| figure | before | after | target | verdict (after) |", "|---|---|---|---|---|"]
    else:
        out += ["## Targets", "", "| figure | value | target | verdict |", "|---|---|---|---|"]
    for key, v in s["targets"].items():
        sign = "≥" if v.get("at_least") else "≤"
        unit = v.get("unit", "×")
        value = f"{fmt(v['value'])}{unit}"
        if before:
            b = before["targets"].get(key, {}).get("value")
            value = f"{fmt(b)}{unit} | {value}"
        out.append(f"| {v['what']} | {value} | {sign} {v['target']}{unit} | {v['verdict']} |")
    if instructions and instructions.get("after"):
        a, b = instructions["after"], instructions.get("before") or {}
        out += ["", "## Instructions per step (callgrind, bench/instructions.sh)", "",
                "| route | before | after | after / before |", "|---|---|---|---|"]
        for route, n in a.items():
            out.append(f"| {route} | {b.get(route, '–')} | {n} | {fmt(ratio(n, b.get(route)))} |")
        pc, pf = a.get("plant_core"), a.get("plant_fmi")
        if pc and pf:
            out.append(f"\nPlant step through the C API / quadcore, in instructions: {fmt(ratio(pf, pc))}× "
                       f"(before {fmt(ratio(b.get('plant_fmi'), b.get('plant_core')))}×).")
    n = s["native"]
    out += ["", "## Native (criterion, median of the rounds' medians)", "",
            "| step | quadcore [ns] | fmi2 C API [ns] | ratio (median of per-round ratios) |", "|---|---|---|---|"]
    for law, v in n["controller_step"].items():
        out.append(f"| controller, {law} | {fmt(v['core_ns'], 4)} | {fmt(v['fmi_ns'], 4)} | {fmt(v['ratio'])} |")
    p = n["plant_step"]
    out.append(f"| plant, RK4 1 sub-step | {fmt(p['core_ns'], 4)} | {fmt(p['fmi_ns'], 4)} | {fmt(p['ratio'])} |")
    out += ["", "| 40 s paper run (h = 1 ms) | s |", "|---|---|"]
    for k, v in n["paper_loop_s"].items():
        out.append(f"| {k} | {v:.4f} |")
    out += ["", "| RK4 sub-steps | plant step quadcore [ns] | fmi2 C API [ns] |", "|---|---|---|"]
    for v in n["plant_substeps"]:
        out.append(f"| {v['substeps']} | {fmt(v['core_ns'], 4)} | {fmt(v['fmi_ns'], 4)} |")
    out += ["", "| parallel C-API paper runs (threads) | wall [s] | runs/s |", "|---|---|---|"]
    for v in n["parallel"]:
        out.append(f"| {v['threads']} | {v['wall_s']:.3f} | {v['runs_per_s']:.2f} |")
    py = s["python"]
    if "loop" in py:
        out += ["", "## Python (interleaved rounds, medians)", "",
                "| route (40 s paper run) | total [s] | per step [µs] | set-up [s] |", "|---|---|---|---|"]
        for name, v in py["loop"].items():
            out.append(f"| {name} | {v['total_s']:.4f} | {fmt(v['per_step_us'], 4)} | {fmt(v['setup_s'])} |")
    if "steps" in py:
        out += ["", "| fmpy loop against communication steps | per step [µs] (slope) | fixed [ms] |", "|---|---|---|"]
        for label, v in py["steps"]["fmpy_loop"].items():
            out.append(f"| {label} | {v['per_step_us']:.3f} | {v['intercept_ms']:.2f} |")
        out += ["", "| container, 40 s: communication step | fmi2DoStep calls | total [s] |", "|---|---|---|"]
        for v in py["steps"]["container"]["points"]:
            out.append(f"| {v['communication_step'] or 'whole run'} | {v['calls']} | {v['total']:.4f} |")
    if "substeps" in py:
        out += ["", "| fmpy loop, RK4 sub-steps | " + " | ".join(py["substeps"]) + " [µs/step] |",
                "|---" * (1 + len(py["substeps"])) + "|"]
        counts = [p["substeps"] for p in next(iter(py["substeps"].values()))["points"]]
        for i, m in enumerate(counts):
            out.append(f"| {m} | " + " | ".join(f"{v['points'][i]['per_step_us']:.1f}" for v in py["substeps"].values()) + " |")
    if "dask" in py:
        d = py["dask"]
        out += ["", f"| Dask workers ({d['stop']} s evaluations) | evaluations/s | start-up [s] |", "|---|---|---|"]
        for v in d["points"]:
            out.append(f"| {v['workers']} | {v['median']:.2f} | {v['startup_s']:.2f} |")
    if "tuner" in py:
        d = py["tuner"]
        out += ["", f"| tuner, {d['stop']} s cases ({len(d['cases'])} per candidate) | Dask workers "
                "| paper-length cases/s | cluster CPU ms per case |", "|---|---|---|---|"]
        for v in d["points"]:
            cpu = v.get("cpu_ms_per_case", {}).get("median")
            out.append(f"| {v['variant']} | {v['workers']} | {v['median']:.2f} | {fmt(cpu)} |")
        out.append(f"| in process, serial (no Dask) | – | {d['serial']['median']:.2f} | – |")
        out += ["", f"Set-up of one case in process (reset, {d['assignments']} assignments, "
                f"initialisation, metrics; a one-step run): {d['serial']['setup_us']:.0f} µs. "
                "A one-step task on 2 Dask workers: "
                f"{d['task_overhead_ms']['median']:.2f} ms of worker time."]
    m = s.get("machine")
    if m:
        b = m["before"]
        out += ["", "## Machine", "", f"{b['lscpu'].get('Model name', '?')}, {b['nproc']} CPUs; "
                f"load average before {', '.join(f'{x:.2f}' for x in b['loadavg'])}, after "
                f"{', '.join(f'{x:.2f}' for x in m['after']['loadavg'])}; tuning job running: "
                f"{b['tune_running']} / {m['after']['tune_running']}"]
    return "\n".join(out) + "\n"


def plots(s: dict[str, Any]) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    IMG.mkdir(parents=True, exist_ok=True)
    written = []
    # 1. One paper run by every route.
    routes = [(f"native: {k}", v) for k, v in s["native"]["paper_loop_s"].items()]
    for name, v in s["python"].get("loop", {}).items():
        routes.append((name, v["total_s"]))
    if routes:
        routes.sort(key=lambda r: r[1])
        fig, ax = plt.subplots(figsize=(8, 0.38 * len(routes) + 1.2))
        ax.barh([r[0] for r in routes], [r[1] for r in routes], color="tab:blue")
        ax.set_xscale("log")
        ax.set_xlabel("one 40 s paper run, h = 1 ms [s] (log)")
        for i, (_, v) in enumerate(routes):
            ax.text(v, i, f" {v:.3g}", va="center", fontsize=8)
        ax.set_title("Routes: wall time of one paper run (median)")
        fig.tight_layout()
        path = IMG / "bench_routes.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    # 2. Scaling: steps, sub-steps, parallel runs.
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    py = s["python"]
    ax = axes[0]
    if "steps" in py:
        for label, v in py["steps"]["fmpy_loop"].items():
            ax.plot([p["steps"] for p in v["points"]], [p["loop"] for p in v["points"]], "o-",
                    label=f"fmpy loop, {label} ({v['per_step_us']:.1f} µs/step)")
        c = py["steps"]["container"]["points"]
        ax.plot([p["calls"] for p in c], [p["total"] for p in c], "s--",
                label="container, 40 s run, x = fmi2DoStep calls")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("communication steps")
    ax.set_ylabel("wall time [s]")
    ax.set_title("cost against communication steps")
    ax.legend(fontsize=7)
    ax = axes[1]
    sub = s["native"]["plant_substeps"]
    if sub:
        ax.plot([v["substeps"] for v in sub], [v["core_ns"] / 1e3 for v in sub], "o-", label="native plant step, quadcore")
        ax.plot([v["substeps"] for v in sub], [v["fmi_ns"] / 1e3 for v in sub], "o-", label="native plant step, fmi2 C API")
    for label, v in py.get("substeps", {}).items():
        ax.plot([p["substeps"] for p in v["points"]], [p["per_step_us"] for p in v["points"]], "s--",
                label=f"fmpy loop step, {label}")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("RK4 sub-steps per 1 ms step (h / max_substep)")
    ax.set_ylabel("µs per step")
    ax.set_title("cost against RK4 sub-steps")
    ax.legend(fontsize=7)
    ax = axes[2]
    par = s["native"]["parallel"]
    if par:
        ax.plot([v["threads"] for v in par], [v["runs_per_s"] for v in par], "o-",
                label="native C-API paper runs/s (threads)")
    if "dask" in py:
        d = py["dask"]["points"]
        ax.plot([v["workers"] for v in d], [v["median"] * py["dask"]["stop"] / 40.0 for v in d], "s--",
                label="Dask tuner, container evaluations/s (per 40 s equivalent)")
    ax.set_xlabel("parallel runs (threads / Dask workers); 2 cores")
    ax.set_ylabel("40 s paper runs per second")
    ax.set_title("throughput against parallel runs")
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = IMG / "bench_scaling.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)
    return written


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--criterion", type=Path, default=ROOT / "target" / "criterion")
    parser.add_argument("--python", type=Path, default=RESULTS / "python.json")
    parser.add_argument("--before-criterion", type=Path, default=ROOT / "target" / "bench" / "baseline" / "criterion")
    parser.add_argument("--before-python", type=Path, default=RESULTS / "python_before.json")
    parser.add_argument("--instructions", type=Path, default=RESULTS / "instructions.json")
    parser.add_argument("--baseline", default="88fb9d3", help="the before build's commit, for the tables")
    parser.add_argument("--no-plots", action="store_true")
    args = parser.parse_args()
    RESULTS.mkdir(parents=True, exist_ok=True)

    def load(criterion: Path, saved: Path, python: Path) -> tuple[dict[str, Any], dict[str, Any] | None]:
        nat = native(criterion)
        if nat:
            saved.write_text(json.dumps(nat, indent=1) + "\n")
        elif saved.is_file():
            nat = json.loads(saved.read_text())
        return nat, (json.loads(python.read_text()) if python.is_file() else None)

    nat, py = load(args.criterion, RESULTS / "native.json", args.python)
    s = summarise(nat, py)
    s["baseline"] = args.baseline
    bnat, bpy = load(args.before_criterion, RESULTS / "native_before.json", args.before_python)
    before = summarise(bnat, bpy) if bnat or bpy else None
    if before:
        s["before"] = before
    instructions = json.loads(args.instructions.read_text()) if args.instructions.is_file() else None
    if instructions:
        s["instructions"] = instructions
    (RESULTS / "summary.json").write_text(json.dumps(s, indent=1) + "\n")
    md = markdown(s, before, instructions)
    (RESULTS / "summary.md").write_text(md)
    print(md)
    if not args.no_plots:
        for p in plots(s):
            print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
