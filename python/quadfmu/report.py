"""``python -m quadfmu report``: the committed tuned sets judged on what the tuner never saw.

For each controller and each of its parameter sets (the FMU defaults, the paper's Table 2 set,
the tuned set), through the fmpy loop (the reference semantics):

* the paper scenario: ISE, RMS over [10, 40] s, chatter, peak tilt;
* the same with pose noise (σ = 1 mm, 1 mrad, seed 1): chatter and ISE;
* held out: ``figure8``, ``gusts``, and the paper scenario on a heavier vehicle (plant mass and
  inertias +30 %, the controller keeping the nominal values).

Writes ``results/report/report.json`` and the figures ``convergence.png`` (best feasible J
against evaluations, all four) and ``tuned_vs_default.png`` beside it; ``--publish``: the
committed ``tuning/report.json``, ``docs/img/convergence.png`` and ``tuned_vs_default.png``.
"""

from __future__ import annotations

import json
import math
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any, Mapping

from .gains import load_gains
from .metrics import compute_metrics
from .names import CONTROLLER_LABELS, CONTROLLERS
from .paths import data_path, default_fmu_dir, fmu_paths, repo_root
from .simulation import RunConfig, simulate

#: The tuning protocol's noise: σ 1 mm on x, y, z and 1 mrad on φ, θ, ψ, fixed seed.
NOISE = (1e-3, 1e-3, 1)
#: The heavier vehicle of the held-out set (the controller keeps its nominal mass 2 kg).
HEAVY = (("plant.m", 2.6), ("plant.Ix", 1.625), ("plant.Iy", 1.625), ("plant.Iz", 3.25))
#: (case name, scenario, extra plant settings, pose noise)
CASES: tuple[tuple[str, str, tuple, Any], ...] = (
    ("paper", "paper", (), None),
    ("paper+noise", "paper", (), NOISE),
    ("figure8", "figure8", (), None),
    ("gusts", "gusts", (), None),
    ("heavy", "paper", HEAVY, None),
)
SETS: tuple[str, ...] = ("default", "table2", "tuned")


def _summary(metrics: Mapping[str, Any]) -> dict[str, Any]:
    return {
        "ise": metrics["ise"], "J": sum(metrics["ise"].values()),
        "rms_mm": {a: 1e3 * metrics["rms"][a] for a in "xyz"},
        "chatter": metrics["chatter"], "peak_tilt_deg": metrics["peak_tilt_deg"],
        "max_abs_error": metrics["max_abs_error"], "finite": metrics["finite"],
        "startup_peak_m": max(metrics["startup_peak_error"][a] for a in "xyz"),
    }


def _job(config: RunConfig) -> dict[str, Any]:
    return _summary(compute_metrics(simulate(config)))


def parameter_sets(tuning_dir: Path) -> dict[str, dict[str, tuple]]:
    """set name → controller key → ``controller.NAME`` assignments."""
    table2 = load_gains(tuning_dir / "paper-table2.json").assignments()
    out: dict[str, dict[str, tuple]] = {"default": {}, "table2": {}, "tuned": {}}
    for key in CONTROLLERS:
        out["default"][key] = ()
        out["table2"][key] = table2
        path = tuning_dir / f"{key}.json"
        if path.exists():
            out["tuned"][key] = load_gains(path).assignments()
    return out


def evaluate(fmu_dir: Path, tuning_dir: Path, jobs: int = 2) -> dict[str, Any]:
    """Every (controller, set, case) run; the report document."""
    sets = parameter_sets(tuning_dir)
    keys: list[tuple[str, str, str]] = []
    configs: list[RunConfig] = []
    for key, code in CONTROLLERS.items():
        for set_name in SETS:
            if key not in sets[set_name]:
                continue
            for case, scenario, plant, noise in CASES:
                keys.append((key, set_name, case))
                configs.append(RunConfig(fmu_dir=fmu_dir, controller=code, scenario=scenario,
                                         start_values=sets[set_name][key] + plant,
                                         pose_noise=noise))
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(_job, configs))
    doc: dict[str, Any] = {"cases": {c[0]: {"scenario": c[1], "plant": dict(c[2]), "pose_noise": c[3]}
                                     for c in CASES},
                           "results": {}}
    for (key, set_name, case), res in zip(keys, results):
        doc["results"].setdefault(key, {}).setdefault(set_name, {})[case] = res
    return doc


def markdown(doc: Mapping[str, Any]) -> str:
    """The README tables: Table 3 three ways, and the held-out cases."""
    from .names import PAPER_ISE

    lines = ["| controller | set | ISE x | ISE y | ISE z | J | RMS x, y, z [mm] | start-up peak "
             "\\|e\\| [m] | chatter | chatter, noise | peak tilt [°] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for key, code in CONTROLLERS.items():
        px, py, pz = PAPER_ISE[code]
        lines.append(f"| {CONTROLLER_LABELS[code]} | paper Table 3 | {px} | {py} | {pz} | "
                     f"{px + py + pz:.4g} | | | | | |")
        for set_name in SETS:
            r = doc["results"].get(key, {}).get(set_name)
            if not r:
                continue
            p, n = r["paper"], r["paper+noise"]
            rms = ", ".join(f"{p['rms_mm'][a]:.2f}" for a in "xyz")
            lines.append(
                f"| | {set_name} | {p['ise']['x']:.4g} | {p['ise']['y']:.4g} | {p['ise']['z']:.4g}"
                f" | {p['J']:.4g} | {rms} | {p['startup_peak_m']:.3f} | {p['chatter']:.4f} | "
                f"{n['chatter']:.3g} | "
                f"{p['peak_tilt_deg']:.1f} |")
    lines += ["", "| controller | set | figure8 J / RMS max [mm] / start-up peak [m] | gusts "
              "J / RMS max [mm] / start-up peak [m] | heavy J / RMS max [mm] / start-up peak [m] "
              "| heavy peak tilt [°] |", "|---|---|---|---|---|---|"]
    for key, code in CONTROLLERS.items():
        for set_name in ("default", "tuned"):
            r = doc["results"].get(key, {}).get(set_name)
            if not r:
                continue
            cells = [f"{r[c]['J']:.4g} / {max(r[c]['rms_mm'].values()):.2f} / "
                     f"{r[c]['startup_peak_m']:.3f}"
                     for c in ("figure8", "gusts", "heavy")]
            lines.append(f"| {CONTROLLER_LABELS[code]} | {set_name} | " + " | ".join(cells)
                         + f" | {r['heavy']['peak_tilt_deg']:.1f} |")
    return "\n".join(lines)


def plot_convergence(tuning_dir: Path, path: Path) -> Path:
    """Best feasible J so far against the number of evaluations, one line per controller."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for key, code in CONTROLLERS.items():
        f = tuning_dir / f"{key}.json"
        if not f.exists():
            continue
        doc = json.loads(f.read_text())
        best, xs, ys = math.inf, [], []
        for n, (_, value, feasible) in enumerate(doc["convergence"], 1):
            if feasible and value < best:
                best = value
            if math.isfinite(best):
                xs.append(n)
                ys.append(best)
        ax.plot(xs, ys, label=f"{CONTROLLER_LABELS[code]} (J = {best:.3g})")
    ax.set_yscale("log")
    ax.set_xlabel("closed-loop evaluations (through QuadrotorLoop.fmu)")
    ax.set_ylabel("best feasible J = ISE x + y + z [m² s]")
    ax.set_title("CMA-ES tuning, same protocol, budget and seed for all four")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_tuned_vs_default(fmu_dir: Path, tuning_dir: Path, path: Path) -> Path:
    """Tracking error norm and roll torque of each controller, default against tuned."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from .metrics import tracking_error

    sets = parameter_sets(tuning_dir)
    fig, axes = plt.subplots(2, 4, figsize=(14, 6), sharex=True)
    for j, (key, code) in enumerate(CONTROLLERS.items()):
        for set_name, style in (("default", "C0"), ("tuned", "C3")):
            if key not in sets[set_name]:
                continue
            r = simulate(RunConfig(fmu_dir=fmu_dir, controller=code,
                                   start_values=sets[set_name][key]))
            e = np.linalg.norm(tracking_error(r), axis=1)
            s = slice(None, None, 10)
            axes[0, j].semilogy(r.t[s], np.maximum(e[s], 1e-5), style, lw=0.8, label=set_name)
            axes[1, j].plot(r.t[s], r.col("tau_x")[s], style, lw=0.6, label=set_name)
        axes[0, j].set_title(CONTROLLER_LABELS[code])
        axes[0, j].set_ylabel("|e| [m]")
        axes[1, j].set_ylabel("tau_x [N·m]")
        axes[1, j].set_xlabel("t [s]")
        axes[0, j].legend()
    fig.suptitle("paper scenario: FMU defaults against the tuned set (two-FMU fmpy loop)")
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def _relative(path: Path, root: Path) -> Path:
    try:
        return path.resolve().relative_to(root.resolve())
    except ValueError:
        return path


def main_report(fmu_dir: Path | None = None, tuning_dir: Path | None = None,
                img_dir: Path | None = None, jobs: int = 2,
                out: Path | None = None) -> dict[str, Any]:
    """Run everything, write ``out/report.json`` (default results/report/) and the figures
    (in ``img_dir``, default ``out``); return the document. The committed report
    (tuning/report.json, docs/img/) is replaced only by ``python -m quadfmu report --publish``."""
    from .outputs import results_dir

    fmu_dir = Path(fmu_dir or default_fmu_dir())
    fmu_paths(fmu_dir)
    root = repo_root()
    tuning_dir = Path(tuning_dir or data_path("tuning"))
    out = Path(out or results_dir("report"))
    img_dir = Path(img_dir or out)
    out.mkdir(parents=True, exist_ok=True)
    doc = evaluate(fmu_dir, tuning_dir, jobs)
    figures = [plot_convergence(tuning_dir, img_dir / "convergence.png"),
               plot_tuned_vs_default(fmu_dir, tuning_dir, img_dir / "tuned_vs_default.png")]
    doc["figures"] = [str(_relative(f, root)) for f in figures]
    doc["markdown"] = markdown(doc)
    (out / "report.json").write_text(json.dumps(doc, indent=1) + "\n")
    return doc

