"""ModelStructure of the four FMUs and what tools do with it.

* The closed loop scenario → controller ↔ sensor ↔ plant, wired as ``quadfmu.interop.container.links`` wires
  ``QuadrotorLoop.fmu``, has no algebraic loop, neither at communication points (``<Outputs>``)
  nor in Initialization Mode (``<InitialUnknowns>``), read from the generated XML
  (``modelDescription/``, packaged unchanged into the FMUs). With the ``dependencies`` of the
  InitialUnknowns left out, as before (FMI 2.0: "depends on all knowns", inputs included), the
  same graph has the loop OMSimulator reported.
* Outputs read in Initialization Mode through fmpy follow the start values set there.
* The plant alone, simulated with its start values, hovers.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from graphlib import CycleError, TopologicalSorter
from pathlib import Path

import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from quadfmu.interop.container import ORDER, links

ROOT = Path(__file__).resolve().parents[2]
XML = ROOT / "modelDescription"


def _structure(model: str, drop_initial_dependencies: bool = False):
    """{phase: {unknown: [knowns]}} of ``model`` from its XML; ``None`` for "all knowns"."""
    root = ET.parse(XML / f"{model}.xml").getroot()
    names = [sv.get("name") for sv in root.iter("ScalarVariable")]
    out = {}
    for phase, element in (("step", "Outputs"), ("init", "InitialUnknowns")):
        rows = {}
        section = root.find("ModelStructure").find(element)
        for u in (section if section is not None else []):
            deps = u.get("dependencies")
            if phase == "init" and drop_initial_dependencies:
                deps = None
            rows[names[int(u.get("index")) - 1]] = (
                None if deps is None else [names[int(i) - 1] for i in deps.split()])
        out[phase] = rows
    return out


def _graph(phase: str, drop_initial_dependencies: bool = False):
    """Predecessors of every (model, variable) in the loop at ``phase``."""
    variables = {m: read_model_description(str(XML / f"{m}.xml")).modelVariables for m in ORDER}
    graph: dict[tuple[str, str], set[tuple[str, str]]] = {}
    for model in ORDER:
        inputs = [v.name for v in variables[model] if v.causality == "input"]
        knowns = inputs + [v.name for v in variables[model]
                           if v.initial == "exact" or v.causality == "parameter"]
        for unknown, deps in _structure(model, drop_initial_dependencies)[phase].items():
            if deps is None:  # absent attribute: all knowns of the phase
                deps = knowns if phase == "init" else inputs
            # A continuous state is a known too (the plant's outputs are its states, each
            # depending on itself): held between steps, it is no path through the loop.
            deps = [d for d in deps if d != unknown]
            graph.setdefault((model, unknown), set()).update((model, d) for d in deps)
    for src, out, dst, inp in links(variables):
        graph.setdefault((dst, inp), set()).add((src, out))
    return graph


@pytest.mark.parametrize("phase", ["step", "init"])
def test_closed_loop_dependency_graph_has_no_cycle(phase):
    graph = _graph(phase)
    order = list(TopologicalSorter(graph).static_order())  # raises CycleError on a loop
    # The loop really is closed through the graph: the plant's pose reaches the controller's
    # thrust at communication points (direct feedthrough), and nothing reaches the plant's z.
    if phase == "step":
        assert order.index(("QuadrotorPlant", "x")) < order.index(("QuadrotorController", "thrust"))
        assert ("QuadrotorController", "x") in graph[("QuadrotorController", "thrust")]
        # through the sensor: plant x → sensor x → measured.x → controller x
        assert ("QuadrotorSensor", "measured.x") in graph[("QuadrotorController", "x")]
        assert ("QuadrotorSensor", "x") in graph[("QuadrotorSensor", "measured.x")]
        assert ("QuadrotorPlant", "x") in graph[("QuadrotorSensor", "x")]
    assert not graph[("QuadrotorPlant", "z")] - {("QuadrotorPlant", "init.z")}


@pytest.mark.parametrize("other", ["QuadrotorPlant", "QuadrotorScenario"])
def test_without_initial_dependencies_the_loop_is_algebraic(other):
    """The negative control: the XML as it was (InitialUnknowns without ``dependencies``): the
    controller and the plant (through the sensor), and the controller and the scenario, each
    form a loop."""
    pair = {"QuadrotorController", other} | ({"QuadrotorSensor"} if other == "QuadrotorPlant" else set())
    graph = _graph("init", drop_initial_dependencies=True)
    sub = {n: {p for p in preds if p[0] in pair} for n, preds in graph.items() if n[0] in pair}
    with pytest.raises(CycleError) as e:
        TopologicalSorter(sub).prepare()
    assert {m for m, _ in e.value.args[1]} == pair


def test_initial_unknowns_are_the_outputs_calculated_parameters_and_derivatives():
    """FMI 2.0 section 2.2.8: every output (initial = calculated), calculated parameter and
    state derivative, in index order, each with an explicit dependencies attribute; Derivatives
    (the plant's Model Exchange) list exactly the variables with a ``derivative`` attribute, and
    every state an output."""
    for model in ORDER:
        root = ET.parse(XML / f"{model}.xml").getroot()
        svs = list(root.iter("ScalarVariable"))
        derivatives = [i + 1 for i, sv in enumerate(svs)
                       if sv.find("Real") is not None and sv.find("Real").get("derivative")]
        want = [i + 1 for i, sv in enumerate(svs)
                if sv.get("causality") in ("output", "calculatedParameter")
                or i + 1 in derivatives]
        structure = root.find("ModelStructure")
        unknowns = structure.find("InitialUnknowns")
        assert [int(u.get("index")) for u in unknowns] == want, model
        assert all(u.get("dependencies") is not None for u in unknowns), model
        listed = structure.find("Derivatives")
        if model == "QuadrotorPlant":
            assert [int(u.get("index")) for u in listed] == derivatives and len(derivatives) == 16
            states = [int(svs[i - 1].find("Real").get("derivative")) for i in derivatives]
            assert all(svs[k - 1].get("causality") == "output" for k in states)
            assert (root.find("ModelExchange") is not None) and len(set(states)) == 16
        else:
            assert listed is None and not derivatives and root.find("ModelExchange") is None, model


def _instance(fmu_dir: Path, model: str) -> tuple[FMU2Slave, dict[str, int]]:
    path = str(fmu_dir / f"{model}.fmu")
    md = read_model_description(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), instanceName=model,
                    modelIdentifier=md.coSimulation.modelIdentifier)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


def test_outputs_read_in_initialization_mode_follow_the_start_values(fmu_dir):
    plant, pv = _instance(fmu_dir, "QuadrotorPlant")
    assert plant.getReal([pv["z"]]) == [0.0]
    plant.setReal([pv["init.z"]], [5.0])
    assert plant.getReal([pv["z"]]) == [5.0]
    plant.exitInitializationMode()
    assert plant.getReal([pv["z"]]) == [5.0]
    plant.terminate()
    plant.freeInstance()

    ctrl, cv = _instance(fmu_dir, "QuadrotorController")
    ctrl.setBoolean([cv["td_start_at_measurement"]], [False])
    ctrl.setReal([cv["x_ref"], cv["vx"], cv["phi_dot"]], [0.5, 0.2, 0.1])
    outputs = [cv[n] for n in ("thrust", "tau_x", "u_x")]
    law1 = ctrl.getReal(outputs)
    ctrl.setInteger([cv["controller"]], [4])
    pid = ctrl.getReal(outputs)
    assert pid != law1
    # An invalid value: fmi2Error naming it, the instance still in initializationMode.
    ctrl.setInteger([cv["controller"]], [7])
    with pytest.raises(FMICallException) as e:
        ctrl.getReal(outputs)
    assert e.value.status == 3  # fmi2Error
    ctrl.setInteger([cv["controller"]], [4])  # a fixed parameter: refused in the error state
    assert ctrl.getReal(outputs) == pid
    ctrl.exitInitializationMode()
    assert ctrl.getReal(outputs) == pid
    ctrl.terminate()
    ctrl.freeInstance()


@pytest.mark.parametrize("input_mode", [1, 2])
def test_plant_alone_with_its_start_values_hovers(fmu_dir, input_mode):
    """``fmpy simulate QuadrotorPlant.fmu``: the inputs start at hover (thrust m*g, rotors at
    the hover speed), so the vehicle stays where it starts (it fell 490 m in 10 s when the
    thrust started at 0)."""
    result = simulate_fmu(str(fmu_dir / "QuadrotorPlant.fmu"), stop_time=10.0,
                          output_interval=0.1,
                          start_values={"input_mode": input_mode, "init.z": 1.0})
    for name, start in (("x", 0.0), ("y", 0.0), ("z", 1.0), ("phi", 0.0), ("theta", 0.0)):
        assert max(abs(v - start) for v in result[name]) < 1e-9, name


def test_plant_input_start_values_do_not_follow_the_mass(fmu_dir):
    """Start values are constants of the XML: with another mass the thrust input still
    starts at 2 kg * g (documented in the book, docs/book/src/fmus.md), so the heavier vehicle
    sinks."""
    md = read_model_description(str(fmu_dir / "QuadrotorPlant.fmu"))
    start = {v.name: v.start for v in md.modelVariables}
    assert float(start["thrust"]) == 2.0 * 9.81
    assert math.isclose(float(start["omega_1"]), math.sqrt(2.0 * 9.81 / (4 * 8e-6)))
    result = simulate_fmu(str(fmu_dir / "QuadrotorPlant.fmu"), stop_time=2.0,
                          output_interval=0.1, start_values={"m": 3.0})
    assert result["z"][-1] < -1.0
