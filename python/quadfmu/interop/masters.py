"""The loop's FMUs under four co-simulation masters (scripts/masters.py, README "Masters").

Each runner takes the FMU folder, the communication step h and the stop time, runs the paper
scenario (CGNFTSMC, FMU defaults) over t_k = k·h < stop and returns the ISE per axis (against
the raw reference, Σ e_k²·h), J and the number of steps:

* :func:`fmpy_loop`: quadfmu.sim.loop.simulate, the fmpy loop ordered by dependencies
  (plant outputs → (sensor →) controller → plant inputs): no delay;
* :func:`container`: QuadrotorLoop.fmu (fmucontainer, sequential, inner step 1 ms whatever h);
* :func:`ssp_fmpy`: QuadrotorLoop.ssp in fmpy's SSP master (quadfmu.interop.ssp): Jacobi, one step of
  delay on the measured pose (sensor → controller) and one on the command, connectors start
  at 0;
* :func:`libcosim`: the four FMUs in libcosim (libcosimpy), connected as
  quadfmu.interop.container.links, fixed-step Jacobi master: one step of delay on the measured pose
  and one on the command, initial outputs exchanged at initialisation.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any, Callable

from . import ssp
from .container import LOOP_FMU, ORDER, SCENARIO_FMU, LoopEvaluator
from ..analysis.metrics import compute_metrics
from ..sim.loop import RunConfig, number_of_steps, simulate
from .wiring import loop_links

STOP = 40.0
AXES = ("x", "y", "z")


def _result(ise: dict[str, float], steps: int, wall: float) -> dict[str, Any]:
    return {"ise": ise, "J": sum(ise.values()), "steps": steps, "wall_s": round(wall, 2)}


def fmpy_loop(fmu_dir: Path, h: float, stop: float = STOP) -> dict[str, Any]:
    t0 = time.perf_counter()
    result = simulate(RunConfig(fmu_dir=fmu_dir, controller=1, scenario="paper", step=h, stop=stop))
    metrics = compute_metrics(result)
    return _result({a: metrics["ise"][a] for a in AXES}, len(result), time.perf_counter() - t0)


def container(fmu_dir: Path, h: float, stop: float = STOP) -> dict[str, Any]:
    t0 = time.perf_counter()
    with LoopEvaluator(fmu_dir / f"{LOOP_FMU}.fmu", communication_step=h) as ev:
        m = ev.evaluate({}, "paper", stop=stop)
    return _result({a: m[f"ise.{a}"] for a in AXES}, number_of_steps(stop, 1e-3),
                   time.perf_counter() - t0)


def ssp_fmpy(fmu_dir: Path, h: float, stop: float = STOP) -> dict[str, Any]:
    t0 = time.perf_counter()
    # fmpy's master steps while time < stop_time with time accumulated (time += h): stopping at
    # stop − h/2 gives exactly the steps t_k < stop.
    rows = ssp.simulate(fmu_dir / f"{ssp.LOOP}.ssp", stop_time=stop - h / 2, step_size=h)
    last = rows[-1]
    return _result({a: float(last[f"Scenario.ise.{a}"]) for a in AXES}, len(rows),
                   time.perf_counter() - t0)


def libcosim(fmu_dir: Path, h: float, stop: float = STOP) -> dict[str, Any]:
    from libcosimpy.CosimEnums import CosimErrorCode
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    t0 = time.perf_counter()
    log_output_level(CosimLogLevel.WARNING)
    step_ns = int(round(h * 1e9))
    ex = CosimExecution.from_step_size(step_size=step_ns)
    index, refs = {}, {}
    for model in ORDER:
        index[model] = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_dir / f"{model}.fmu"),
                                                          instance_name=model))
        refs[model] = {v.name.decode(): v.reference for v in ex.slave_variables(index[model])}
    for src, out, dst, inp in loop_links(fmu_dir):
        ex.connect_real_variables(index[src], refs[src][out], index[dst], refs[dst][inp])
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    steps = number_of_steps(stop, h)
    if not ex.simulate_until(target_time=steps * step_ns):
        raise RuntimeError(f"libcosim failed: {ex.status()}")
    status = ex.status()
    if status.error_code != CosimErrorCode.SUCCESS.value:
        raise RuntimeError(f"libcosim failed: {status}")
    values = observer.last_real_values(index[SCENARIO_FMU], [refs[SCENARIO_FMU][f"ise.{a}"] for a in AXES])
    return _result(dict(zip(AXES, map(float, values))), steps, time.perf_counter() - t0)


MASTERS: dict[str, tuple[str, Callable[..., dict[str, Any]]]] = {
    "fmpy_loop": ("Gauss-Seidel by dependencies, no delay", fmpy_loop),
    "container": ("fmucontainer sequential, inner step 1 ms, disturbance one sample early", container),
    "ssp_fmpy": ("Jacobi, one step of delay on the measured pose and on the command, connectors "
                 "start at 0", ssp_fmpy),
    "libcosim": ("Jacobi, one step of delay on the measured pose and on the command", libcosim),
}
