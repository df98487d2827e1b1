"""A Python master of the paper loop with the plant as model exchange (test helper).

The scenario, sensor and controller FMUs run as co-simulation, sampled at t_k = k*h; the plant is
either the CS plant (``plant="cs"``: ``doStep(t_k, h)``, its fixed-sub-step RK4) or the ME plant
(``plant="me"``) integrated from t_k to t_{k+1} by fmpy's CVODE (``fmpy.sundials.CVodeSolver``,
BDF, as ``fmpy.simulation.simulateME`` uses it), its inputs held over the interval (zero-order
hold). The inputs jump at every t_k, so CVODE is re-initialised there (``CVodeReInit``) instead of
integrating across the jump.

Exchange at each t_k, the order of quadfmu.sim.loop: plant outputs → sensor → scenario outputs →
controller (reference, measured pose and rates) → controller outputs → plant inputs (command,
rotor speeds, disturbances) → scenario inputs (pose, command, rotor speeds); then every FMU steps
to t_{k+1} (the scenario by ``(k+1)*h - t_k``, landing on the grid point exactly). FMI 2.0 or 3.0
FMUs, as ``fmu_dir`` holds.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import fmpy
import numpy as np
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.sundials import CVodeSolver

from quadfmu.names import (
    CONTROLLER_FMU, CONTROLLER_INPUTS, PLANT_FMU, PLANT_INPUTS, PLANT_OUTPUTS, REFERENCE,
    SCENARIO_FMU, SCENARIO_INPUTS, SCENARIO_OUTPUTS, SENSOR_FMU, SENSOR_INPUTS, SENSOR_OUTPUTS,
)

#: The controller outputs the plant and the scenario take: thrust, torques, rotor speeds.
COMMAND_AND_SPEEDS = PLANT_INPUTS[:8]


def has_model_exchange(path: Path) -> bool:
    """Whether the FMU at ``path`` declares <ModelExchange>."""
    return fmpy.read_model_description(str(path)).modelExchange is not None


class _Instance:
    """One FMU instance (FMI 2.0 or 3.0, CS or ME) behind getReal/setReal by name."""

    def __init__(self, path: Path, kind: str, name: str,
                 start_values: Mapping[str, Any] | None = None) -> None:
        md = fmpy.read_model_description(str(path))
        self.md, self.fmi3 = md, md.fmiVersion.startswith("3")
        self.vars = {v.name: v for v in md.modelVariables}
        iface = md.coSimulation if kind == "cs" else md.modelExchange
        if iface is None:
            raise ValueError(f"{path} declares no {'CoSimulation' if kind == 'cs' else 'ModelExchange'}")
        cls = {("cs", False): FMU2Slave, ("me", False): FMU2Model,
               ("cs", True): FMU3Slave, ("me", True): FMU3Model}[(kind, self.fmi3)]
        self.fmu = cls(guid=md.guid, unzipDirectory=fmpy.extract(str(path)),
                       modelIdentifier=iface.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        if not self.fmi3:
            self.fmu.setupExperiment(startTime=0.0)
        for n, value in (start_values or {}).items():
            self._set(n, value)
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def vrs(self, names) -> list[int]:
        return [self.vars[n].valueReference for n in names]

    def _set(self, name: str, value: Any) -> None:
        v = self.vars[name]
        if v.type in ("Real", "Float64"):
            self.set_real([v.valueReference], [float(value)])
        elif self.fmi3:
            self.fmu.setInt32([v.valueReference], [int(value)])
        else:
            self.fmu.setInteger([v.valueReference], [int(value)])

    def get_real(self, vrs: list[int]) -> list[float]:
        return self.fmu.getFloat64(vrs) if self.fmi3 else self.fmu.getReal(vrs)

    def set_real(self, vrs: list[int], values) -> None:
        if self.fmi3:
            self.fmu.setFloat64(vrs, list(values))
        else:
            self.fmu.setReal(vrs, list(values))

    def free(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


class _Slave(_Instance):
    """A co-simulation FMU: ``do_step(t, h)`` is its doStep."""

    def __init__(self, path: Path, name: str, start_values=None) -> None:
        super().__init__(path, "cs", name, start_values)

    def do_step(self, t: float, h: float) -> None:
        self.fmu.doStep(t, h)


class _NoInput:
    """CVodeSolver's input object: the master sets the plant's inputs itself (held over a step)."""

    def apply(self, *args, **kwargs) -> None:
        pass


class MePlant(_Instance):
    """The plant as model exchange, in continuous-time mode; ``do_step(t, h)`` re-initialises
    CVODE at t (the inputs were just set) and integrates to t + h with them held."""

    def __init__(self, path: Path, name: str, start_values=None, rtol: float = 1e-10) -> None:
        super().__init__(path, "me", name, start_values)
        m, md = self.fmu, self.md
        update = m.updateDiscreteStates if self.fmi3 else m.newDiscreteStates
        while True:
            needed, terminate = update()[:2]
            if terminate:
                raise RuntimeError(f"{name}: terminate requested at the initial event update")
            if not needed:
                break
        m.enterContinuousTimeMode()
        self.needs_completed_step = md.modelExchange.needsCompletedIntegratorStep
        self.solver = CVodeSolver(
            nx=md.numberOfContinuousStates, nz=md.numberOfEventIndicators,
            get_x=m.getContinuousStates, set_x=m.setContinuousStates,
            get_dx=m.getContinuousStateDerivatives if self.fmi3 else m.getDerivatives,
            get_z=m.getEventIndicators, get_nominals=m.getNominalsOfContinuousStates,
            set_time=m.setTime, input=_NoInput(), startTime=0.0, relativeTolerance=rtol)
        self.rhs_calls = 0
        self._count_rhs()

    def _count_rhs(self) -> None:
        """Wrap the solver's derivative callback to count the FMU's derivative evaluations."""
        get_dx = self.solver.get_dx

        def counted(dx, nx):
            self.rhs_calls += 1
            return get_dx(dx, nx)

        self.solver.get_dx = counted

    def do_step(self, t: float, h: float) -> None:
        self.solver.reset(t)
        _, _, t_end = self.solver.step(t, t + h)
        self.fmu.setTime(t_end)
        if self.needs_completed_step:
            self.fmu.completedIntegratorStep()


def paper_loop(fmu_dir: Path, stop: float, h: float = 1e-3, plant: str = "cs",
               plant_start: Mapping[str, Any] | None = None,
               rtol: float = 1e-10) -> dict[str, Any]:
    """The loop run to ``stop`` (``floor(stop/h)`` steps): ``t`` (t_k), ``plant`` (the plant's
    pose and rates at t_k, PLANT_OUTPUTS order), ``reference`` (x_ref y_ref z_ref psi_ref at t_k),
    ``command`` (thrust, torques, rotor speeds applied over [t_k, t_{k+1})) and, for the ME plant,
    ``rhs_calls`` (the derivative evaluations CVODE made)."""
    if plant not in ("cs", "me"):
        raise ValueError(f"plant must be 'cs' or 'me', got {plant!r}")
    n = max(1, int(np.floor(stop / h + 1e-9)))
    fmus: dict[str, _Instance] = {}
    try:
        fmus["scenario"] = _Slave(fmu_dir / f"{SCENARIO_FMU}.fmu", "scenario")
        fmus["sensor"] = _Slave(fmu_dir / f"{SENSOR_FMU}.fmu", "sensor")
        fmus["controller"] = _Slave(fmu_dir / f"{CONTROLLER_FMU}.fmu", "controller")
        path = fmu_dir / f"{PLANT_FMU}.fmu"
        p = (_Slave(path, "plant", plant_start) if plant == "cs"
             else MePlant(path, "plant", plant_start, rtol))
        fmus["plant"] = p
        s, m, c = fmus["scenario"], fmus["sensor"], fmus["controller"]
        p_out, p_in = p.vrs(PLANT_OUTPUTS), p.vrs(PLANT_INPUTS)
        m_in, m_out = m.vrs(SENSOR_INPUTS), m.vrs(SENSOR_OUTPUTS)
        s_out, s_in = s.vrs(SCENARIO_OUTPUTS), s.vrs(SCENARIO_INPUTS)
        c_in, c_out = c.vrs(CONTROLLER_INPUTS), c.vrs(COMMAND_AND_SPEEDS)
        log_p = np.empty((n, len(PLANT_OUTPUTS)))
        log_r = np.empty((n, len(REFERENCE)))
        log_c = np.empty((n, len(COMMAND_AND_SPEEDS)))
        for k in range(n):
            t = k * h
            pose_rates = p.get_real(p_out)
            m.set_real(m_in, pose_rates)
            measured = m.get_real(m_out)
            ref_dist = s.get_real(s_out)
            c.set_real(c_in, list(ref_dist[:4]) + list(measured))
            command = c.get_real(c_out)
            p.set_real(p_in, list(command) + list(ref_dist[4:]))
            s.set_real(s_in, list(pose_rates[:6]) + list(command))
            log_p[k], log_r[k], log_c[k] = pose_rates, ref_dist[:4], command
            p.do_step(t, h)
            c.do_step(t, h)
            m.do_step(t, h)
            s.do_step(t, (k + 1) * h - t)
        out = {"t": np.arange(n) * h, "plant": log_p, "reference": log_r, "command": log_c}
        if plant == "me":
            out["rhs_calls"] = p.rhs_calls
        return out
    finally:
        for f in fmus.values():
            f.free()
