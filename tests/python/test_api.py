"""``quadfmu.run`` in fmpy's style: start values as a dict, controllers by name, custom scenarios
from callables and arrays, validated options and errors in the FMUs' terms (real FMUs)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import quadfmu
from quadfmu import ParamChange, RunConfig, Scenario, run, sample_scenario
from quadfmu.errors import FmuError, ParameterError
from quadfmu.names import DISTURBANCE, REFERENCE


def test_a_dict_of_start_values_sets_those_variables(fmu_dir: Path) -> None:
    r = run("pdeso", "hover", fmu_dir=fmu_dir, stop=0.2,
            start_values={"Ix": 1.5, "plant.m": 2.2, "x.omega_c": 3.0, "controller.g": 9.8})
    assert r.plant_parameters["Ix"] == 1.5 and r.plant_parameters["m"] == 2.2
    assert r.controller_parameters["g"] == 9.8
    assert r.settings["assignments"] == {"controller.controller": 3, "plant.Ix": 1.5,
                                         "plant.m": 2.2, "controller.x.omega_c": 3.0,
                                         "controller.g": 9.8}


def test_controller_by_name_or_number_is_the_same_run(fmu_dir: Path) -> None:
    by_name = run("pid", "paper", fmu_dir=fmu_dir, stop=0.3)
    by_number = run(4, "paper", fmu_dir=fmu_dir, stop=0.3)
    assert by_name.settings["controller"] == 4
    assert np.array_equal(by_name.data, by_number.data)
    assert not np.array_equal(by_name.data, run(3, "paper", fmu_dir=fmu_dir, stop=0.3).data)


def test_run_of_a_config_is_the_same_run(fmu_dir: Path) -> None:
    config = RunConfig(fmu_dir=fmu_dir, controller="nftsmc", scenario="figure8", stop=0.3)
    a, b = run(config), run("nftsmc", "figure8", fmu_dir=fmu_dir, stop=0.3)
    assert np.array_equal(a.data, b.data)
    with pytest.raises(TypeError, match="takes no other options; got stop"):
        run(config, stop=1.0)


def test_custom_scenario_from_arrays_equals_the_named_one(fmu_dir: Path) -> None:
    """The paper scenario's own profiles given as arrays fly the same run, bit for bit, without
    the scenario FMU (and with no online metrics, which need its reference)."""
    n, h = 500, 1e-3
    ref, dist = sample_scenario("paper", np.arange(n) * h, fmu_dir)
    named = run(1, "paper", fmu_dir=fmu_dir, stop=n * h)
    custom = run(1, Scenario(reference=ref, disturbance=dist), fmu_dir=fmu_dir)
    assert len(custom) == n and custom.stop == pytest.approx(n * h)
    assert np.array_equal(custom.data, named.data)
    assert custom.settings["profiles"] == {"reference": "array", "disturbance": "array"}
    assert "scenario" not in custom.fmus and custom.online_metrics == {}
    assert named.online_metrics["ise.x"] > 0


def test_custom_scenario_from_a_callable(fmu_dir: Path) -> None:
    """A vertical climb with a yaw ramp, given as a function of the time grid, is what the
    controller receives as its reference (logged as x_ref ... psi_ref)."""
    def climb(t):
        return np.column_stack([np.zeros_like(t), np.zeros_like(t), 0.5 * t, 0.1 * t])

    r = run("cgnftsmc", Scenario("climb", reference=climb, stop=2.0), fmu_dir=fmu_dir)
    assert len(r) == 2000 and r.settings["scenario"] == "climb"
    np.testing.assert_array_equal(r.cols(REFERENCE), climb(r.t))
    assert not r.cols(DISTURBANCE).any()  # no disturbance given: zero
    assert abs(r.col("z")[-1] - 1.0) < 0.2 and r.col("psi")[-1] > 0.05  # it climbs and turns


def test_a_named_reference_with_a_custom_disturbance(fmu_dir: Path) -> None:
    """Scenario("paper", disturbance=...): the helix from the scenario FMU, my gust."""
    def gust(t):
        d = np.zeros((len(t), 6))
        d[(t >= 0.5) & (t < 1.0), 0] = 3.0
        return d

    r = run(1, Scenario("paper", disturbance=gust), fmu_dir=fmu_dir, stop=1.5)
    paper = run(1, "paper", fmu_dir=fmu_dir, stop=1.5)
    assert np.array_equal(r.cols(REFERENCE), paper.cols(REFERENCE))
    np.testing.assert_array_equal(r.cols(DISTURBANCE), gust(r.t))
    assert r.online_metrics and r.online_metrics["ise.x"] != paper.online_metrics["ise.x"]


def test_a_custom_scenario_by_callables_needs_a_stop_time(fmu_dir: Path) -> None:
    with pytest.raises(ParameterError, match="needs a stop time"):
        run(1, Scenario(reference=lambda t: np.zeros((len(t), 4))), fmu_dir=fmu_dir)


@pytest.mark.parametrize(("kwargs", "error", "needle"), [
    ({"start_values": {"x.kk1": 1.0}}, ParameterError,
     r"unknown variable 'x\.kk1' .*did you mean x\.k1"),
    ({"start_values": {"x.k1": "fast"}}, ParameterError,
     r"invalid value 'fast' for Real variable 'x\.k1'"),
    ({"start_values": {"x.m": 2.5}}, ParameterError,
     r"invalid value 2\.5 for Integer variable 'x\.m'"),
    ({"start_values": {"g": 9.8}}, ParameterError, r"write controller\.g or plant\.g"),
    ({"start_values": {"scenario.scenario": 2}}, ParameterError,
     r"scenario\.scenario is set by the loop"),
    ({"start_values": "x.k1=1"}, ParameterError, "not the string"),
    ({"controller": "lqr"}, ParameterError, r"unknown controller 'lqr'.*variable 'controller'"),
    ({"scenario": "loop-the-loop"}, ParameterError, "unknown scenario 'loop-the-loop'"),
    ({"changes": [ParamChange(0.1, "x.k1", 2.0)], "vehicle": "no-such-vehicle"}, ParameterError,
     "unknown vehicle 'no-such-vehicle'"),
    ({"gains": "no-such-set"}, ParameterError, "no-such-set.json: cannot read gains file"),
    ({"start_values": {"x.k1": -1.0}}, FmuError, r"x\.k1 = -1 must be finite and > 0"),
])
def test_bad_options_name_the_fmu_variable(fmu_dir: Path, kwargs, error, needle) -> None:
    kwargs = {"controller": 1, **kwargs}
    with pytest.raises(error, match=needle) as info:
        run(kwargs.pop("controller"), kwargs.pop("scenario", "hover"), fmu_dir=fmu_dir, stop=0.1,
            **kwargs)
    assert "SPEC" not in str(info.value)


def test_on_refused_continue_records_and_goes_on(fmu_dir: Path) -> None:
    r = run(1, "hover", fmu_dir=fmu_dir, stop=0.2,
            changes=[ParamChange(0.1, "x.k1", -1.0, on_refused="continue"),
                     ParamChange(0.15, "disturbance_gain", 2.0)])
    refused, accepted = r.events
    assert refused["accepted"] is False and "x.k1" in refused["message"]
    assert accepted == {"t": 0.15, "name": "scenario.disturbance_gain", "value": 2.0,
                        "accepted": True}
    with pytest.raises(ParameterError, match="on_refused must be one of"):
        ParamChange(0.1, "x.k1", -1.0, on_refused="skip")


def test_vehicle_and_gains_from_the_api_are_the_clis(fmu_dir: Path) -> None:
    """vehicle= and gains= set what --vehicle and --gains set: the preset's plant and controller
    values, then the gains file's, then start_values on top."""
    r = run("pdeso", "hover", fmu_dir=fmu_dir, stop=0.1, vehicle="hummingbird",
            gains="hummingbird/pdeso", start_values={"controller.x.omega_c": 2.5})
    a = r.settings["assignments"]
    assert a["plant.m"] == 0.68 and a["plant.input_mode"] == 2
    assert a["controller.x.omega_c"] == 2.5
    assert quadfmu.make_config("pdeso", fmu_dir=fmu_dir, gains="pdeso").start_values
