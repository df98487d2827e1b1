"""The fmpy closed loop: controller FMU + plant FMU, sampled at t_k = k*h.

Order at each communication point t_k (t_k computed as ``k*h``, never accumulated):

1. ``plant.getReal(pose + rates)``
2. ``controller.setReal(reference(t_k) + pose + rates)`` (rates 0 in ``zero_velocity`` mode;
   with ``pose_noise`` the pose the controller sees has Gaussian noise added, the plant's and the
   metrics' pose none)
3. ``controller.getReal(thrust tau_x tau_y tau_z + logged extras)``
4. ``plant.setReal(thrust tau_x tau_y tau_z omega_1..4 + d(t_k))`` (the plant uses the rotor
   speeds only in its rotor-speed input mode, ``plant.input_mode``)
5. log the row for t_k
6. ``plant.doStep(t_k, h)``, then ``controller.doStep(t_k, h)``

Names are resolved to value references once; each group is one vector fmi2GetReal/fmi2SetReal
call on preallocated ctypes buffers shared with numpy views. Reference and disturbance are
evaluated on the whole grid before the loop.
"""

from __future__ import annotations

import math
import platform
import sys
from contextlib import ExitStack
from ctypes import c_double, c_uint
from dataclasses import asdict, dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any, Mapping

import numpy as np
from fmpy.fmi1 import FMICallException
from tqdm import tqdm

from .errors import FmuError, ParameterError
from .fmu import FmuInstance, Variable
from .metrics import true_lumped_disturbance
from .names import (
    CONTROLLER_FMU,
    CONTROLLER_INPUTS,
    CONTROLLER_OUTPUTS,
    DISTURBANCE,
    PLANT_FMU,
    PLANT_INPUTS,
    PLANT_OUTPUTS,
    PLANT_PARAMETERS,
    REFERENCE,
    TRUE_LUMPED,
)
from .params import Assignment, resolve
from .paths import default_fmu_dir, fmu_paths
from .results import RunResult
from .scenarios import Scenario, get_scenario

#: Steps per progress-bar update / per inner loop chunk.
_CHUNK = 1000
#: Index of the first rate within the controller input vector (reference 4 + pose 6).
_RATES_AT = len(REFERENCE) + 6

#: Candidate naming patterns for the plant's six drag coefficients (SPEC §5 leaves them open).
_DRAG_PATTERNS: tuple[str, ...] = ("k{}", "k_{}", "drag.k{}", "drag_k{}", "drag{}", "kd{}")


@dataclass(frozen=True)
class ParamChange:
    """Set variable ``name`` to ``value`` before the exchange at the first t_k >= ``t``.

    ``on_refused="raise"`` aborts the run when the FMU refuses the value; ``"continue"`` records
    the refusal (with the FMU's message) in the run's events and goes on with the old value.
    """

    t: float
    name: str
    value: Any
    on_refused: str = "raise"


@dataclass(frozen=True)
class RunConfig:
    """Everything that defines a run."""

    fmu_dir: Path = field(default_factory=default_fmu_dir)
    controller: int = 1
    scenario: str = "paper"
    step: float = 1e-3
    stop: float | None = None  # None: the scenario's stop time
    params: tuple[tuple[str, Any], ...] = ()
    changes: tuple[ParamChange, ...] = ()
    zero_velocity: bool = False
    #: (σ on x, y, z [m], σ on φ, θ, ψ [rad], seed): Gaussian noise on the measured pose (SPEC §9
    #: reports chatter with (1e-3, 1e-3, seed)); None: noise-free.
    pose_noise: tuple[float, float, int] | None = None
    logging_on: bool = False
    progress: bool = False


@dataclass
class SimState:
    """Saved FMU states of both FMUs at step ``k`` (see :meth:`CoSimulation.get_state`)."""

    k: int
    controller: Any
    plant: Any


def number_of_steps(stop: float, step: float) -> int:
    """Communication points t_k = k*h in [0, stop): floor(stop/h), robust to rounding."""
    if not (step > 0 and math.isfinite(step)):
        raise ParameterError(f"step size must be positive and finite, got {step}")
    if not (stop > 0 and math.isfinite(stop)):
        raise ParameterError(f"stop time must be positive and finite, got {stop}")
    return max(1, int(math.floor(stop / step + 1e-9)))


def step_index(t: float, step: float) -> int:
    """First k with k*h >= t (up to rounding)."""
    return max(0, int(math.ceil(t / step - 1e-9)))


def drag_names(variables: Mapping[str, Variable]) -> tuple[str, ...]:
    """Names of the plant's drag coefficients k1..k6 (first matching naming pattern)."""
    for pattern in _DRAG_PATTERNS:
        names = tuple(pattern.format(i) for i in range(1, 7))
        if all(n in variables for n in names):
            return names
    drag = sorted(
        v.name for v in variables.values()
        if v.causality == "parameter" and v.type == "Real" and "drag" in (v.description or "").lower()
    )
    if len(drag) == 6:
        return tuple(drag)
    raise ParameterError("cannot find the plant's six drag coefficients in its modelDescription")


def _extra_outputs(variables: Mapping[str, Variable], known: tuple[str, ...]) -> tuple[str, ...]:
    """Real outputs an FMU declares beyond ``known`` (logged too), in value-reference order."""
    extra = [v for v in variables.values() if v.causality == "output" and v.type == "Real"
             and v.name not in known]
    return tuple(v.name for v in sorted(extra, key=lambda v: v.vr))


class _Channel:
    """A preallocated vector of value references and values for one getReal/setReal group."""

    def __init__(self, fmu: FmuInstance, names: tuple[str, ...]) -> None:
        self.names = names
        self.n = len(names)
        self.vrs = (c_uint * self.n)(*fmu.vrs(names))
        self.buffer = (c_double * self.n)()
        self.values = np.ctypeslib.as_array(self.buffer)


def _pose_noise(spec: tuple[float, float, int] | None, n: int) -> np.ndarray | None:
    """(n, 6) Gaussian pose noise from numpy's PCG64 with the given seed, or None."""
    if spec is None:
        return None
    sigma_pos, sigma_att, seed = spec
    if not (sigma_pos >= 0 and sigma_att >= 0 and math.isfinite(sigma_pos + sigma_att)):
        raise ParameterError(f"pose noise sigmas must be finite and >= 0, got {spec[:2]}")
    scale = np.array([sigma_pos] * 3 + [sigma_att] * 3)
    return np.random.default_rng(int(seed)).standard_normal((n, 6)) * scale


def versions() -> dict[str, str]:
    """Versions of Python and the packages used."""
    out = {"python": platform.python_version()}
    for package in ("quadfmu", "fmpy", "numpy", "matplotlib", "tqdm"):
        try:
            out[package] = metadata.version(package)
        except metadata.PackageNotFoundError:
            out[package] = "unknown"
    return out


class CoSimulation:
    """Both FMUs, instantiated and initialized inside ``with``; step with :meth:`advance_to`."""

    def __init__(self, config: RunConfig) -> None:
        self.config = config
        self.scenario: Scenario = get_scenario(config.scenario)
        self.h = float(config.step)
        self.stop = float(config.stop if config.stop is not None else self.scenario.stop)
        self.n_steps = number_of_steps(self.stop, self.h)
        controller_path, plant_path = fmu_paths(config.fmu_dir)
        self.controller = FmuInstance(controller_path, "controller", config.logging_on,
                                      expected=CONTROLLER_FMU)
        self.plant = FmuInstance(plant_path, "plant", config.logging_on, expected=PLANT_FMU)
        self.tables = {"controller": self.controller.variables, "plant": self.plant.variables}
        self.assignments = self._initial_assignments()
        self.changes = self._resolve_changes()
        self.times = np.arange(self.n_steps) * self.h
        self.reference = np.ascontiguousarray(self.scenario.reference(self.times))
        self.disturbance = np.ascontiguousarray(self.scenario.disturbance(self.times))
        self.noise = _pose_noise(config.pose_noise, self.n_steps)
        self.plant_extra = _extra_outputs(self.plant.variables, PLANT_OUTPUTS)
        self.controller_extra = _extra_outputs(self.controller.variables, CONTROLLER_OUTPUTS)
        self._plant_out = _Channel(self.plant, PLANT_OUTPUTS + self.plant_extra)
        self._plant_in = _Channel(self.plant, PLANT_INPUTS)
        self._ctrl_in = _Channel(self.controller, CONTROLLER_INPUTS)
        self._ctrl_out = _Channel(self.controller, CONTROLLER_OUTPUTS + self.controller_extra)
        self._drag = drag_names(self.plant.variables)
        self.plant_log = np.full((self.n_steps, self._plant_out.n), np.nan)
        self.controller_log = np.full((self.n_steps, self._ctrl_out.n), np.nan)
        self.k = 0
        self.events: list[dict[str, Any]] = []
        self.plant_parameters: dict[str, float] = {}
        self._stack: ExitStack | None = None

    # ------------------------------------------------------------------ set-up
    def _initial_assignments(self) -> tuple[Assignment, ...]:
        """The controller selector followed by the user's assignments, all resolved."""
        selector = resolve("controller.controller", self.config.controller, self.tables)
        return (selector,) + tuple(resolve(n, v, self.tables) for n, v in self.config.params)

    def _resolve_changes(self) -> tuple[tuple[int, ParamChange, Assignment], ...]:
        """(step index, change, resolved assignment), sorted by time."""
        out = [(step_index(c.t, self.h), c, resolve(c.name, c.value, self.tables))
               for c in self.config.changes]
        return tuple(sorted(out, key=lambda item: item[0]))

    def _fmu(self, target: str) -> FmuInstance:
        """The FMU instance for a target key."""
        return self.controller if target == "controller" else self.plant

    def __enter__(self) -> "CoSimulation":
        with ExitStack() as stack:
            for fmu in (self.controller, self.plant):
                stack.enter_context(fmu)
                fmu.setup(0.0, self.stop)
            for a in self.assignments:
                self._fmu(a.target).set_value(a.variable, a.value)
            self.controller.initialize()
            self.plant.initialize()
            self.plant_parameters = self._read_plant_parameters()
            self._stack = stack.pop_all()
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        stack, self._stack = self._stack, None
        if stack is not None:
            stack.__exit__(exc_type, exc, tb)

    def _read_plant_parameters(self) -> dict[str, float]:
        """m, g, Ix, Iy, Iz, l and the drag coefficients (as k1..k6) after initialization."""
        names = PLANT_PARAMETERS + self._drag
        values = self.plant.get_reals(self.plant.vrs(names))
        params = dict(zip(PLANT_PARAMETERS, values[: len(PLANT_PARAMETERS)]))
        params.update({f"k{i}": v for i, v in enumerate(values[len(PLANT_PARAMETERS):], 1)})
        return params

    # ------------------------------------------------------------------ stepping
    def advance_to(self, k_end: int, bar: tqdm | None = None) -> None:
        """Run steps k = self.k .. k_end - 1 (applying due parameter changes)."""
        k_end = min(int(k_end), self.n_steps)
        while self.k < k_end:
            for k_change, change, assignment in self.changes:
                if k_change == self.k:
                    self._apply_change(change, assignment)
            stop = min(k_end, self.k + _CHUNK, self._next_change_after(self.k))
            self._loop(self.k, stop)
            if bar is not None:
                bar.update(stop - self.k)
            self.k = stop

    def advance_until(self, t: float) -> None:
        """Run up to (not including) the first communication point t_k >= t."""
        self.advance_to(step_index(t, self.h))

    def run_to_end(self, progress: bool | None = None) -> None:
        """Run all remaining steps, with a tqdm bar on stderr if ``progress`` (runs > 1 s)."""
        show = self.config.progress if progress is None else progress
        with tqdm(total=self.n_steps, initial=self.k, unit="step", unit_scale=True, delay=1.0,
                  disable=not show, file=sys.stderr, leave=False,
                  desc=f"controller {self.config.controller}") as bar:
            self.advance_to(self.n_steps, bar)

    def _next_change_after(self, k: int) -> int:
        """Index of the next scheduled change strictly after k (or n_steps)."""
        return next((kc for kc, _, _ in self.changes if kc > k), self.n_steps)

    def _apply_change(self, change: ParamChange, assignment: Assignment) -> None:
        """Apply one scheduled change; record it (and a refusal, if allowed) in events."""
        event = {"t": self.k * self.h, "name": assignment.label, "value": assignment.value}
        try:
            self.set_assignment(assignment)
        except FmuError as err:
            if change.on_refused != "continue" or not err.is_discard:
                raise
            self.events.append({**event, "accepted": False, "message": str(err)})
            return
        self.events.append({**event, "accepted": True})

    def set_variable(self, name: str, value: Any) -> None:
        """Set a variable by name between steps (FmuError with status Discard when refused)."""
        self.set_assignment(resolve(name, value, self.tables))

    def set_assignment(self, assignment: Assignment) -> None:
        """Set a resolved assignment on its FMU (clearing that FMU's log first)."""
        fmu = self._fmu(assignment.target)
        fmu.log.clear()
        try:
            fmu.set_value(assignment.variable, assignment.value)
        except FmuError as err:  # add the communication point to the FMU's message
            raise FmuError(err.fmu, err.function, err.status, err.log_message, self.k * self.h) from None

    def _loop(self, k_start: int, k_end: int) -> None:
        """The hot loop: steps k_start .. k_end - 1, no name lookups, no allocations per step."""
        h = self.h
        ref, dist = self.reference, self.disturbance
        plant_log, ctrl_log = self.plant_log, self.controller_log
        p_out, p_in, c_in, c_out = self._plant_out, self._plant_in, self._ctrl_in, self._ctrl_out
        p_vals, p_in_vals, c_in_vals, c_vals = p_out.values, p_in.values, c_in.values, c_out.values
        ps, cs = self.plant.slave, self.controller.slave
        pc, cc = ps.component, cs.component
        p_get, p_set, p_step = ps.fmi2GetReal, ps.fmi2SetReal, ps.fmi2DoStep
        c_get, c_set, c_step = cs.fmi2GetReal, cs.fmi2SetReal, cs.fmi2DoStep
        n_pose_rates = len(PLANT_OUTPUTS)
        zero_velocity = self.config.zero_velocity
        noise = self.noise
        stage, k = 0, k_start
        try:
            for k in range(k_start, k_end):
                t = k * h
                stage = 0
                p_get(pc, p_out.vrs, p_out.n, p_out.buffer)
                c_in_vals[:4] = ref[k]
                c_in_vals[4:] = p_vals[:n_pose_rates]
                if zero_velocity:
                    c_in_vals[_RATES_AT:] = 0.0
                if noise is not None:
                    c_in_vals[4:_RATES_AT] += noise[k]
                stage = 1
                c_set(cc, c_in.vrs, c_in.n, c_in.buffer)
                stage = 2
                c_get(cc, c_out.vrs, c_out.n, c_out.buffer)
                p_in_vals[:8] = c_vals[:8]  # thrust, torques, rotor speeds
                p_in_vals[8:] = dist[k]
                stage = 3
                p_set(pc, p_in.vrs, p_in.n, p_in.buffer)
                plant_log[k] = p_vals
                ctrl_log[k] = c_vals
                stage = 4
                p_step(pc, t, h, 0)
                stage = 5
                c_step(cc, t, h, 0)
        except FMICallException as exc:
            self.k = k
            raise self._loop_error(stage, exc, k * h) from None

    def _loop_error(self, stage: int, exc: FMICallException, t: float) -> FmuError:
        """FmuError for a failure at a loop stage (which FMU, which call)."""
        what = (
            (self.plant, "fmi2GetReal(pose, rates)"),
            (self.controller, "fmi2SetReal(reference, pose, rates)"),
            (self.controller, "fmi2GetReal(outputs)"),
            (self.plant, "fmi2SetReal(thrust, torques, rotor speeds, disturbances)"),
            (self.plant, "fmi2DoStep"),
            (self.controller, "fmi2DoStep"),
        )[stage]
        return what[0].error(what[1], exc, t)

    # ------------------------------------------------------------------ states
    def get_state(self) -> SimState:
        """fmi2GetFMUstate of both FMUs at the current step."""
        return SimState(self.k, self.controller.get_state(), self.plant.get_state())

    def set_state(self, state: SimState) -> None:
        """fmi2SetFMUstate of both FMUs; the log continues from the saved step."""
        self.controller.set_state(state.controller)
        self.plant.set_state(state.plant)
        self.k = state.k

    def free_state(self, state: SimState) -> None:
        """fmi2FreeFMUstate of both FMUs."""
        self.controller.free_state(state.controller)
        self.plant.free_state(state.plant)

    def plant_outputs(self) -> np.ndarray:
        """Current plant outputs (pose + rates + extras), read now."""
        return np.array(self.plant.get_reals(list(self._plant_out.vrs)))

    # ------------------------------------------------------------------ results
    def settings(self) -> dict[str, Any]:
        """The run's settings for the results file."""
        cfg = asdict(self.config)
        cfg["fmu_dir"] = str(self.config.fmu_dir)
        cfg.update(stop=self.stop, n_steps=self.n_steps, scenario_description=self.scenario.description,
                   assignments={a.label: a.value for a in self.assignments})
        return cfg

    def result(self) -> RunResult:
        """The log of steps 0 .. k-1 as a :class:`RunResult` (copies)."""
        n = self.k
        state = self.plant_log[:n, : len(PLANT_OUTPUTS)]
        lumped = true_lumped_disturbance(state, self.disturbance[:n], self.plant_parameters)
        columns = (
            ("t",) + PLANT_OUTPUTS + tuple(f"plant.{n_}" for n_ in self.plant_extra) + REFERENCE
            + self._ctrl_out.names + DISTURBANCE + TRUE_LUMPED
        )
        data = np.hstack([
            self.times[:n, None], self.plant_log[:n], self.reference[:n],
            self.controller_log[:n], self.disturbance[:n], lumped,
        ])
        return RunResult(
            columns=columns, data=data, step=self.h, stop=self.stop, settings=self.settings(),
            plant_parameters=dict(self.plant_parameters),
            fmus={"controller": self.controller.info(), "plant": self.plant.info()},
            events=list(self.events),
        )


def run(config: RunConfig) -> RunResult:
    """Run a whole closed-loop simulation and return its log."""
    with CoSimulation(config) as sim:
        sim.run_to_end()
        return sim.result()
