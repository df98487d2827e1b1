"""quadfmu: fmpy closed-loop runner, metrics and plots for the quadrotor FMUs.

Public API::

    from quadfmu import RunConfig, ParamChange, CoSimulation, run, compute_metrics
"""

from __future__ import annotations

from .errors import FmuError, ParameterError, QuadFmuError
from .metrics import compute_metrics, true_lumped_disturbance
from .results import RunResult, read_csv, write_csv, write_json
from .scenarios import SCENARIOS, Scenario, get_scenario
from .simulation import CoSimulation, ParamChange, RunConfig, SimState, run

__version__ = "0.1.0"

__all__ = [
    "CoSimulation", "FmuError", "ParamChange", "ParameterError", "QuadFmuError", "RunConfig",
    "RunResult", "SCENARIOS", "Scenario", "SimState", "compute_metrics", "get_scenario",
    "read_csv", "run", "true_lumped_disturbance", "write_csv", "write_json",
]
