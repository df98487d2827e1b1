"""A Jacobi co-simulation master written out, over the loop's four FMUs (test helper).

At each step every FMU (in quadfmu.interop.ssp.COMPONENTS order) gets its inputs from the outputs read
after the previous step, steps, and then its outputs are read; time accumulates (``time += h``
while ``time < stop``) as in fmpy's SSP master. The connections are quadfmu.interop.container.links.
``zero_start``: every connected value starts at 0.0 (fmpy's SSP master) instead of the FMUs'
outputs after initialisation (libcosim). ``start_values``: Real values set on an FMU (by model
name) after instantiation, before initialisation, as fmpy's SSP master sets its parameter set.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import fmpy
import numpy as np
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from quadfmu.interop import ssp
from quadfmu.interop.container import ORDER, SCENARIO_FMU, links

class _Fmi3:
    """An FMI 3.0 co-simulation instance behind FMU2Slave's few calls used here."""

    def __init__(self, path: Path, md, model: str, name: str,
                 start: Mapping[str, float] | None = None) -> None:
        self.s = FMU3Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(path)),
                           modelIdentifier=model, instanceName=name)
        self.s.instantiate()
        _set_start(self.s.setFloat64, md, start)
        self.s.enterInitializationMode(startTime=0.0)
        self.s.exitInitializationMode()
        self.getReal, self.setReal = self.s.getFloat64, self.s.setFloat64
        self.terminate, self.freeInstance = self.s.terminate, self.s.freeInstance

    def doStep(self, t: float, h: float) -> None:
        self.s.doStep(t, h)


def _set_start(set_real, md, start: Mapping[str, float] | None) -> None:
    """Set the Real start values ``start`` (name -> value) through ``set_real``."""
    if start:
        vrs = {v.name: v.valueReference for v in md.modelVariables}
        set_real([vrs[n] for n in start], [float(v) for v in start.values()])


def _initialized(path: Path, md, model: str, name: str, start: Mapping[str, float] | None = None):
    """The FMU at ``path`` instantiated, ``start`` set, and initialised at time 0 (FMI 2.0 or 3.0)."""
    if md.fmiVersion.startswith("3"):
        return _Fmi3(path, md, model, name, start)
    s = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(path)), modelIdentifier=model,
                  instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    _set_start(s.setReal, md, start)
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s


LOGGED = {"x": ("QuadrotorPlant", "x"), "z": ("QuadrotorPlant", "z"),
          "thrust": ("QuadrotorController", "thrust")}


def jacobi_loop(fmu_dir: Path, stop: float, h: float, zero_start: bool,
                log_all: bool = False,
                start_values: Mapping[str, Mapping[str, float]] | None = None) -> dict[str, np.ndarray]:
    """Logged values after each step (``x``, ``z``, ``thrust``; with ``log_all`` also ``all``,
    every connected value, in sorted (model, output) order) and the scenario's ``ise`` at the
    end. FMI 2.0 or FMI 3.0 FMUs, as ``fmu_dir`` holds."""
    fmus, vrs = {}, {}
    try:
        for name, model in ssp.COMPONENTS:
            md = fmpy.read_model_description(str(fmu_dir / f"{model}.fmu"))
            fmus[model] = _initialized(fmu_dir / f"{model}.fmu", md, model, name,
                                       (start_values or {}).get(model))
            vrs[model] = {v.name: v.valueReference for v in md.modelVariables}
        wiring = links({m: list(fmpy.read_model_description(str(fmu_dir / f"{m}.fmu")).modelVariables)
                        for m in ORDER})

        def read() -> dict[tuple[str, str], float]:
            return {(a, o): fmus[a].getReal([vrs[a][o]])[0] for a, o, _, _ in wiring}

        values = {(a, o): 0.0 for a, o, _, _ in wiring} if zero_start else read()
        log: dict[str, list[float]] = {k: [] for k in LOGGED}
        time = 0.0
        while time < stop:
            for _, model in ssp.COMPONENTS:
                ins = [(i, values[(a, o)]) for a, o, b, i in wiring if b == model]
                fmus[model].setReal([vrs[model][i] for i, _ in ins], [v for _, v in ins])
                fmus[model].doStep(time, h)
            values = read()
            for key, source in LOGGED.items():
                log[key].append(values[source])
            if log_all:
                log.setdefault("all", []).append([values[k] for k in sorted(values)])
            time += h
        out = {k: np.array(v) for k, v in log.items()}
        out["ise"] = np.array(fmus[SCENARIO_FMU].getReal([vrs[SCENARIO_FMU][f"ise.{a}"] for a in "xyz"]))
        return out
    finally:
        for s in fmus.values():
            s.terminate()
            s.freeInstance()
