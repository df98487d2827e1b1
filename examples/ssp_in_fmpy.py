"""The whole loop as an SSP (QuadrotorLoop.ssp, SSP 1.0), run by fmpy's SSP master.

    python ssp_in_fmpy.py                        # CGNFTSMC on the paper helix, 40 s
    python ssp_in_fmpy.py --stop 5 --controller 3 --scenario 4

The .ssp holds the four FMUs, their connections (SystemStructure.ssd) and one parameter set per
component (resources/Controller.ssv, ...), bound on that component with the FMU's own variable
names. Two things fmpy 0.3's `simulate_ssp` does not do, done here: it applies only the
`parameter_set` it is given (not the .ssd's bindings), by names `<component>.<variable>`, and
it sets a Boolean from `value != 0.0` (the .ssv's "false" would be true). fmpy's master is
Jacobi: every FMU steps on the others' outputs of the step before, so the measured pose and
the command arrive one step late (README, "Masters, side by side").
"""

import argparse
from pathlib import Path

import numpy as np
import quadfmu
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import ParameterSet, read_ssd


def bound_parameters(ssp: Path, overrides: dict) -> ParameterSet:
    """Every component's bound parameter sets as one fmpy ParameterSet, names prefixed by the
    component's (`Controller.controller`), Booleans as 1.0 / 0.0."""
    merged = ParameterSet(name="bound parameters")
    for component in read_ssd(str(ssp)).system.elements:
        for binding in component.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    p.name = f"{component.name}.{p.name}"
                    if p.type == "Boolean":
                        p.value = 1.0 if str(p.value).lower() in ("true", "1") else 0.0
                    if p.name in overrides:
                        p.value = overrides[p.name]
                    merged.parameters.append(p)
    return merged


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ssp", type=Path, default=None,
                        help="default: QuadrotorLoop.ssp beside quadfmu's FMUs")
    parser.add_argument("--controller", type=int, default=1,
                        help="1 CGNFTSMC, 2 NFTSMC, 3 PD+ESO, 4 PID-PID")
    parser.add_argument("--scenario", type=int, default=1, help="1 paper, 2 hover, 3 step, ...")
    parser.add_argument("--stop", type=float, default=40.0, help="seconds")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step h [s]")
    args = parser.parse_args()
    ssp = args.ssp or quadfmu.RunConfig().fmu_dir / "QuadrotorLoop.ssp"

    # Parameters are named <component>.<variable> for fmpy (components Scenario, Sensor,
    # Controller, Plant); each component's .ssv names the variable alone.
    parameters = bound_parameters(ssp, {"Controller.controller": str(args.controller),
                                        "Scenario.scenario": str(args.scenario)})
    # stop just short of a multiple of h: the steps from t_k < stop, as quadfmu.run takes them
    rows = simulate_ssp(str(ssp), start_time=0.0, stop_time=args.stop - args.step / 2,
                        step_size=args.step, parameter_set=parameters)

    # One row per step (the values after the step from t_k); columns <component>.<variable>.
    e = np.column_stack([rows[f"Scenario.{a}_ref"] - rows[f"Plant.{a}"] for a in "xyz"])
    late = np.linalg.norm(e[len(e) // 2:], axis=1)
    print(f"{len(rows)} rows, columns such as {', '.join(rows.dtype.names[1:5])}")
    print(f"position at the end: {[float(rows[f'Plant.{a}'][-1]) for a in 'xyz']}")
    print(f"ISE x y z (the scenario FMU's): "
          f"{' '.join(repr(float(rows[f'Scenario.ise.{a}'][-1])) for a in 'xyz')}")
    print(f"RMS |e| over the second half: {1e3 * np.sqrt(np.mean(late ** 2)):.3f} mm")


if __name__ == "__main__":
    main()
