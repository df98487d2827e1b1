"""QuadrotorLoop.ssp (python/quadfmu/interop/ssp.py): the loop as an SSP 1.0 archive, run by fmpy.

* every connection against the FMUs' own modelDescription.xml (inside the archive): the names
  exist, output → input, the types (Real/Integer/Boolean only) and units agree, every input is
  fed exactly once, and the list is the container's (quadfmu.interop.container.links);
* the .ssd and the .ssv files validate against the SSP 1.0 XSDs (fmpy's copies); a broken one
  does not;
* two builds are byte-identical, the FMUs inside are the built ones;
* every component binds its own .ssv with bare names, and there is no system-level binding (the
  form OMSimulator 3.0's importers and SSP 1.0 take for an FMU component);
* no bound name repeats its component's name or OMSimulator's path (its Python SSP layer would
  drop that part);
* the parameters bound in the .ssv files reach the FMUs through fmpy's master (a changed scenario
  code changes the run; a controller gain added to the controller's .ssv changes the trajectory,
  bit for bit as the hand-written Jacobi loop with that gain, and J as quadfmu.run's with it);
* fmpy's SSP master is the Jacobi master quadfmu.interop.ssp describes: bit for bit against a hand-written
  Jacobi loop over the same FMUs (connectors start at 0, every FMU stepped on the outputs of the
  previous step, so the controller measures the pose one step late and the plant applies the
  command one step late);
* against the fmpy loop (quadfmu.sim.loop, no delay): within RTOL_J (below).
"""

from __future__ import annotations

import io
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from jacobi import jacobi_loop  # tests/python/jacobi.py

from quadfmu import RunConfig, compute_metrics, run
from quadfmu.interop import ssp
from quadfmu.interop.container import ORDER, links

NS = {"ssd": ssp.NS["ssd"], "ssc": ssp.NS["ssc"], "ssv": ssp.NS["ssv"]}

#: The paper scenario, shortened (J is almost all start-up: 10 s hold most of the 40 s ISE).
STOP = 10.0
H = 1e-3
#: A non-default controller gain bound through the controller's .ssv: the tracking
#: differentiator's speed on x (default 30). It costs +17 % on J over 2 s in both masters
#: (measured: quadfmu.run 3.7108 -> 4.3447, fmpy's SSP master 3.7309 -> 4.3713).
GAIN, GAIN_VALUE = "x.td.r1", 10.0
#: Relative tolerance on J (ISE x + y + z) of the SSP run in fmpy against the fmpy loop at
#: h = 1 ms. Two things separate them, both from fmpy's Jacobi master (quadfmu.interop.ssp): the
#: controller gets the sensor's measurement of y_{k-1} and the plant applies u_{k-1} instead of
#: u_k (a step of delay on each: +0.01 % on J over 40 s at 1 ms, measured with libcosim, which
#: exchanges the initial outputs: docs/masters.json), and every connector starts at 0.0, so the
#: first step has zero thrust and a zero reference (+0.53 % more, mostly the plant's first step
#: without thrust). Measured: +0.54 % over 40 s (J is start-up). RTOL_J leaves a 3x margin.
RTOL_J = 0.02
#: Largest position difference over the run [m]: measured 3.1 / 11.5 / 10.2 mm on x / y / z,
#: during the start-up (the vehicle covers 1 m across and 2 m up in ≈ 2 s).
ATOL_POSE = 0.03


@pytest.fixture(scope="module")
def ssp_path(fmu_dir, tmp_path_factory) -> Path:
    for model in ORDER:
        if not (fmu_dir / f"{model}.fmu").is_file():
            pytest.skip(f"{fmu_dir}/{model}.fmu absent: run ./build-fmu")
    return ssp.build_ssp(fmu_dir, tmp_path_factory.mktemp("ssp") / "QuadrotorLoop.ssp")


def _ssd(path: Path) -> ET.Element:
    with zipfile.ZipFile(path) as z:
        return ET.fromstring(z.read(ssp.SSD))


def _model_variables(path: Path, source: str) -> dict[str, ET.Element]:
    """name -> ScalarVariable of the FMU ``source`` inside the archive, from its own XML."""
    with zipfile.ZipFile(path) as z, zipfile.ZipFile(io.BytesIO(z.read(source))) as fmu:
        root = ET.fromstring(fmu.read("modelDescription.xml"))
    return {v.get("name"): v for v in root.iter("ScalarVariable")}


def _type(sv: ET.Element) -> tuple[str, str | None]:
    el = next(c for c in sv if c.tag in ("Real", "Integer", "Boolean", "String", "Enumeration"))
    return el.tag, el.get("unit")


def test_every_connection_matches_the_model_descriptions(ssp_path, fmu_dir):
    root = _ssd(ssp_path)
    system = root.find("ssd:System", NS)
    components, connectors = {}, {}
    for comp in system.iterfind("ssd:Elements/ssd:Component", NS):
        name = comp.get("name")
        components[name] = _model_variables(ssp_path, comp.get("source"))
        for conn in comp.iterfind("ssd:Connectors/ssd:Connector", NS):
            sv = components[name].get(conn.get("name"))
            assert sv is not None, f"{name}.{conn.get('name')}: no such FMU variable"
            assert conn.get("kind") == sv.get("causality"), (name, conn.get("name"))
            (type_el,) = list(conn)
            kind = type_el.tag.split("}")[1]
            assert kind in ssp.CONNECTOR_TYPES
            assert (kind, type_el.get("unit")) == _type(sv), (name, conn.get("name"))
            connectors[(name, conn.get("name"))] = (conn.get("kind"), kind, type_el.get("unit"))
    assert set(components) == {name for name, _ in ssp.COMPONENTS}
    fed: dict[tuple[str, str], int] = {}
    found = []
    for c in system.iterfind("ssd:Connections/ssd:Connection", NS):
        start = (c.get("startElement"), c.get("startConnector"))
        end = (c.get("endElement"), c.get("endConnector"))
        assert connectors[start][0] == "output" and connectors[end][0] == "input", (start, end)
        assert connectors[start][1:] == connectors[end][1:], (start, end)  # type and unit
        fed[end] = fed.get(end, 0) + 1
        found.append((start, end))
    inputs = {(comp, n) for comp, vs in components.items() for n, sv in vs.items()
              if sv.get("causality") == "input"}
    assert set(fed) == inputs and set(fed.values()) == {1}, "every FMU input fed exactly once"
    # the container's connection list, nothing more or less
    model_of = dict(ssp.COMPONENTS)
    name_of = {m: n for n, m in ssp.COMPONENTS}
    variables = {m: list(fmpy.read_model_description(str(fmu_dir / f"{m}.fmu")).modelVariables)
                 for m in model_of.values()}
    expected = [((name_of[a], o), (name_of[b], i)) for a, o, b, i in links(variables)]
    assert found == expected


def test_ssd_and_ssv_validate_against_the_ssp_1_0_schema(ssp_path, tmp_path):
    ssp.validate(ssp_path)
    broken = tmp_path / "broken.ssp"
    with zipfile.ZipFile(ssp_path) as z, zipfile.ZipFile(broken, "w") as out:
        for info in z.infolist():
            data = z.read(info)
            if info.filename == ssp.SSVS["Scenario"]:
                data = data.replace(b'<ssv:Integer value="1"', b'<ssv:Integer value="one"', 1)
            out.writestr(info, data)
    with pytest.raises(ValueError, match="resources/Scenario.ssv"):
        ssp.validate(broken)


def _with_controller_parameter(src: Path, out: Path, name: str, value: float) -> Path:
    """A copy of the archive whose controller .ssv also binds the Real ``name`` = ``value``."""
    entry = (f'    <ssv:Parameter name="{name}">\n      <ssv:Real value="{value!r}" />\n'
             f'    </ssv:Parameter>\n  </ssv:Parameters>').encode()
    with zipfile.ZipFile(src) as z, zipfile.ZipFile(out, "w") as o:
        for info in z.infolist():
            data = z.read(info)
            if info.filename == ssp.SSVS["Controller"]:
                assert data.count(b"  </ssv:Parameters>") == 1
                data = data.replace(b"  </ssv:Parameters>", entry)
            o.writestr(info, data)
    return out


def test_every_component_binds_its_own_ssv_with_bare_names(ssp_path):
    """One ``<ssd:ParameterBinding source="resources/<Component>.ssv"/>`` in each component's
    ``<ssd:ParameterBindings>``, names as the FMU's variables (no component prefix), no
    ``prefix`` attribute, no mapping, and no binding on the system.

    The form OMSimulator 3.0 takes on both of its import paths (read in OpenModelica/OMSimulator
    2940ef1, v3.0.0-167, and b3cd458):

    * the Python SSP layer: ``src/OMSimulatorPython/utils.py``, ``parseElements`` calls
      ``parseParameterBindings(component, ...)``, which keeps a ``source`` .ssv found among the
      archive's files (``ssp.py``, ``SSP._extract_ssp``); ``instantiated_model.py``,
      ``InstantiatedModel.setStartValuesFromElements`` → ``setStartValuesFromSSV`` →
      ``setStartValues`` resolves each bare name under ``<system>.<Component>`` (``validate_cref``,
      ``map_cref``, ``validatePath``); OMSimulator's own testsuite binds bare names this way
      (``testsuite/tests/simulation/SimpleSimulation10.py``, ``Gain1.k`` from ``k``);
    * the C++ importer (``oms_importFile``): ``src/OMSimulatorLib/ComponentFMUCS.cpp``,
      ``ComponentFMUCS::NewComponent`` (the component's ``ssd:ParameterBindings`` →
      ``Values::importFromSnapshot`` in ``Values.cpp``), applied in
      ``ComponentFMUCS::instantiate`` → ``setResourcesHelper1`` with ``getValidCref`` (a bare
      name as it is).

    Neither reads the binding's ``prefix`` attribute, hence none here; fmpy reads the
    components' bindings (``fmpy/ssp/ssd.py``, ``_handle_element``) and quadfmu applies them
    (``quadfmu.interop.ssp.bound_parameters``).
    """
    system = _ssd(ssp_path).find("ssd:System", NS)
    assert system.find("ssd:ParameterBindings", NS) is None, "no system-level binding"
    with zipfile.ZipFile(ssp_path) as z:
        ssv_files = {n for n in z.namelist() if n.endswith(".ssv")}
        seen = {}
        for comp in system.iterfind("ssd:Elements/ssd:Component", NS):
            name = comp.get("name")
            children = [c.tag.split("}")[1] for c in comp]
            assert children == ["Connectors", "ParameterBindings"], (name, children)
            (binding,) = comp.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS)
            assert binding.attrib == {"source": f"resources/{name}.ssv"}, (name, binding.attrib)
            assert list(binding) == [], "no inline values, no mapping"
            ssv = ET.fromstring(z.read(binding.get("source")))
            names = [p.get("name") for p in ssv.iterfind("ssv:Parameters/ssv:Parameter", NS)]
            assert names == list(ssp.SSV_PARAMETERS[name]), name
            variables = _model_variables(ssp_path, comp.get("source"))
            for n in names:
                assert variables[n].get("causality") == "parameter", (name, n)  # the FMU's own name
            seen[name] = binding.get("source")
    assert set(seen) == {name for name, _ in ssp.COMPONENTS}
    assert set(seen.values()) == ssv_files == set(ssp.SSVS.values()), "one .ssv per component"


def test_no_bound_name_repeats_its_component(ssp_path):
    # OMSimulator 3.0's Python SSP layer maps a component to model.root.<Component> and drops every
    # part of a bound name that occurs in that path (quadfmu.interop.ssp): with a component
    # "scenario", "scenario.scenario" reached it as "scenario." and crashed it. No part of a
    # bound name here equals its component's name, "model", "root" or the system's name; nor do
    # the names of the tuned sets, which a user binds to the Controller component.
    with zipfile.ZipFile(ssp_path) as z:
        names = {c: [p.get("name") for p in ET.fromstring(z.read(f)).iterfind(
                     "ssv:Parameters/ssv:Parameter", NS)] for c, f in ssp.SSVS.items()}
    assert "scenario" in names["Scenario"] and "controller" in names["Controller"]
    for component, variables in names.items():
        for n in variables:
            assert not set(n.split(".")) & {ssp.LOOP, component, "model", "root"}, (component, n)
    root = Path(__file__).resolve().parents[2]
    for path in sorted((root / "tuning").rglob("*.ssv")):
        for p in ET.parse(path).getroot().iterfind("ssv:Parameters/ssv:Parameter", NS):
            ssp.check_names("Controller", p.get("name"))
    with pytest.raises(ValueError, match="'scenario' repeats its path model.root.scenario"):
        ssp.check_names("scenario", "scenario")
    with pytest.raises(ValueError, match="'Plant'"):
        ssp.check_names("Plant", "Plant.x")
    with pytest.raises(ValueError, match="'root'"):
        ssp.check_names("Plant", "root.x")


def test_archive_is_deterministic_and_holds_the_built_fmus(ssp_path, fmu_dir, tmp_path):
    again = ssp.build_ssp(fmu_dir, tmp_path / "again.ssp")
    assert again.read_bytes() == ssp_path.read_bytes()
    with zipfile.ZipFile(ssp_path) as z:
        assert z.namelist()[:5] == [ssp.SSD, *(ssp.SSVS[name] for name, _ in ssp.COMPONENTS)]
        for _, model in ssp.COMPONENTS:
            assert z.read(f"resources/{model}.fmu") == (fmu_dir / f"{model}.fmu").read_bytes()


def test_bound_parameters_reach_the_fmus(ssp_path, tmp_path):
    ps = ssp.bound_parameters(ssp_path)
    values = {p.name: p.value for p in ps.parameters}
    assert values["Controller.allocation"] == 0.0  # the .ssv's "false", as fmpy needs it
    assert values["Scenario.disturbance"] == 1.0
    assert values["Scenario.scenario"] == "1"
    # the pose noise: the sensor's sigmas on the pose and its seed, at their defaults (none)
    assert {k: float(v) for k, v in values.items() if k.startswith("Sensor.")} == {
        **{f"Sensor.sigma.{c}": 0.0 for c in ("x", "y", "z", "phi", "theta", "psi")},
        "Sensor.seed": 0.0}
    # the same archive with the hover scenario bound: the reference becomes (0, 0, 1)
    hover = tmp_path / "hover.ssp"
    with zipfile.ZipFile(ssp_path) as z, zipfile.ZipFile(hover, "w") as out:
        for info in z.infolist():
            data = z.read(info)
            if info.filename == ssp.SSVS["Scenario"]:
                data = data.replace(b'name="scenario">\n      <ssv:Integer value="1"',
                                    b'name="scenario">\n      <ssv:Integer value="2"')
                assert b'value="2"' in data
            out.writestr(info, data)
    rows = ssp.simulate(hover, stop_time=0.05, step_size=H)
    assert rows["Scenario.z_ref"][-1] == 1.0 and rows["Scenario.x_ref"][-1] == 0.0
    rows = ssp.simulate(ssp_path, stop_time=0.05, step_size=H)
    assert rows["Scenario.z_ref"][-1] > 2.0  # the paper's climbing helix


def test_a_gain_bound_on_the_controller_reaches_the_fmu(ssp_path, fmu_dir, tmp_path):
    """A gain added to the controller's .ssv (bare name, as a tuned set binds it) changes the run
    in fmpy's SSP master, bit for bit as the hand-written Jacobi loop with that start value, and
    J moves as quadfmu.run's with that gain (within RTOL_J of it, +17 % from the default)."""
    tuned = _with_controller_parameter(ssp_path, tmp_path / "gain.ssp", GAIN, GAIN_VALUE)
    ssp.validate(tuned)
    values = {p.name: p.value for p in ssp.bound_parameters(tuned).parameters}
    assert float(values[f"Controller.{GAIN}"]) == GAIN_VALUE
    # bit for bit against the same Jacobi master with the gain set before initialisation
    stop = 1.0
    rows = ssp.simulate(tuned, stop_time=stop, step_size=H)
    hand = jacobi_loop(fmu_dir, stop, H, zero_start=True,
                       start_values={"QuadrotorController": {GAIN: GAIN_VALUE}})
    default = ssp.simulate(ssp_path, stop_time=stop, step_size=H)
    for name, column in (("x", "Plant.x"), ("z", "Plant.z"), ("thrust", "Controller.thrust")):
        np.testing.assert_array_equal(rows[column], hand[name], err_msg=column)
    assert np.max(np.abs(rows["Plant.x"] - default["Plant.x"])) > 1e-3  # the gain moved x
    # J over 2 s against quadfmu.run (the fmpy loop, no delay) with the same gain
    stop = 2.0
    j_ssp = {}
    for label, path in (("default", ssp_path), ("gain", tuned)):
        r = ssp.simulate(path, stop_time=stop - H / 2, step_size=H)
        j_ssp[label] = sum(float(r[f"Scenario.ise.{a}"][-1]) for a in "xyz")
    loop = run(RunConfig(fmu_dir=fmu_dir, controller=1, scenario="paper", step=H, stop=stop,
                         start_values={GAIN: GAIN_VALUE}))
    j_loop = sum(compute_metrics(loop)["ise"][a] for a in "xyz")
    print(f"J over {stop} s: SSP default {j_ssp['default']:.6g}, SSP {GAIN}={GAIN_VALUE} "
          f"{j_ssp['gain']:.6g}, quadfmu.run {GAIN}={GAIN_VALUE} {j_loop:.6g}")
    assert j_ssp["gain"] / j_ssp["default"] - 1 > 0.1
    assert abs(j_ssp["gain"] / j_loop - 1) < RTOL_J


def test_fmpy_ssp_master_is_a_jacobi_master_bit_for_bit(ssp_path, fmu_dir):
    rows = ssp.simulate(ssp_path, stop_time=1.0, step_size=H)
    hand = jacobi_loop(fmu_dir, 1.0, H, zero_start=True)
    assert len(rows) == len(hand["x"])
    for name, column in (("x", "Plant.x"), ("z", "Plant.z"), ("thrust", "Controller.thrust")):
        np.testing.assert_array_equal(rows[column], hand[name], err_msg=column)
    # the first step ran on zero connectors: the plant fell for one step with thrust 0
    assert rows["Plant.z"][0] < 0


def test_fmpy_ssp_run_agrees_with_the_fmpy_loop(ssp_path, fmu_dir):
    rows = ssp.simulate(ssp_path, stop_time=STOP - H / 2, step_size=H)  # steps t_k < STOP
    loop = run(RunConfig(fmu_dir=fmu_dir, controller=1, scenario="paper", step=H, stop=STOP))
    ise = compute_metrics(loop)["ise"]
    n = len(loop)
    assert len(rows) == n
    j_loop = ise["x"] + ise["y"] + ise["z"]
    j_ssp = sum(float(rows[f"Scenario.ise.{a}"][-1]) for a in "xyz")
    print(f"J two-FMU loop {j_loop:.6g}, SSP in fmpy {j_ssp:.6g}, relative {j_ssp / j_loop - 1:+.3%}")
    assert abs(j_ssp / j_loop - 1) < RTOL_J
    # SSP row k holds the outputs after the step [t_k, t_k + h): the loop's sample k + 1
    for axis in "xyz":
        diff = np.max(np.abs(rows[f"Plant.{axis}"][:-1] - loop.col(axis)[1:]))
        print(f"max |d{axis}| = {diff:.3g} m")
        assert diff < ATOL_POSE, axis
