"""``QuadrotorLoop.ssp``: scenario → controller ↔ sensor ↔ plant as an SSP 1.0 system, and fmpy's
run of it.

:func:`build_ssp` (``python -m quadfmu.interop.ssp``, called by ``./build-fmu``) writes
``target/fmu/QuadrotorLoop.ssp``, a zip archive (SSP 1.0, "System Structure and
Parameterization") of

* ``SystemStructure.ssd``: one system ``QuadrotorLoop`` with four FMU components, ``Scenario``
  (QuadrotorScenario), ``Sensor`` (QuadrotorSensor), ``Controller`` (QuadrotorController) and
  ``Plant`` (QuadrotorPlant); on
  each, one connector per connected variable (Real, Integer or Boolean: any other type is an
  error) and, on the scenario, its metric outputs, and one parameter binding; the connections;
  the units the connectors use; the default experiment (0–40 s);
* ``resources/<Component>.ssv`` (:data:`SSVS`): each component's parameter values, bound on that
  component (``<ssd:Component><ssd:ParameterBindings><ssd:ParameterBinding
  source="resources/Controller.ssv"/>``) with the FMU's own variable names (``controller``,
  ``mass``, ``sigma.x``, no component prefix): :data:`SSV_PARAMETERS` at the FMUs' start values.
  There is no system-level binding;
* ``resources/<model>.fmu``: the four FMUs, byte for byte as ``./build-fmu`` packaged them.

Why one binding per component with bare names (SSP 1.0's form for an FMU component: "the names
provided in the parameter source must match the names of the FMU variables", the XSD's
``ParameterBinding`` documentation), read in OpenModelica/OMSimulator 2940ef1 (v3.0.0-167, the
newest master stored for this reading; PyPI's newest OMSimulator, 3.0.0.post198, may be a few
dozen commits later and was not read) and b3cd458 (v3.0.0-111):

* OMSimulator 3.0's Python SSP layer (``OMSimulator.SSP(path).instantiate()``) reads a
  component's bindings in ``OMSimulatorPython/utils.py`` ``parseElements`` →
  ``parseParameterBindings`` (a ``source`` .ssv, looked up among the archive's files by its path,
  or inline ``ssd:ParameterValues``), and ``InstantiatedModel.setStartValuesFromElements`` →
  ``setStartValuesFromSSV`` → ``setStartValues`` resolves each bare name under the component
  (``validate_cref``, ``map_cref``: ``model.root.Controller.controller``). It takes a
  system-level binding with ``<component>.<variable>`` names too (``setStartValuesFromSSV`` of the
  system, ``map_cref``), but both paths end in ``validatePath``, which drops every part of the name
  that also occurs in the mapped path ``model.root.<Component>`` (:func:`check_names`), and since
  5847ede (#1629) a value whose name does not resolve is dropped silently (``_setReal`` no
  longer raises). It ignores the binding's ``prefix`` attribute.
* Its C++ importer (``oms_importFile``) reads a component's bindings in
  ``ComponentFMUCS::NewComponent`` (``Values::importFromSnapshot``: a ``source`` .ssv or inline
  ``ssd:ParameterValues``, optionally with an ``ssd:ParameterMapping``) and applies them in
  ``ComponentFMUCS::instantiate`` → ``setResourcesHelper1`` with ``getValidCref`` (a bare name as
  it is, ``<Component>.<name>`` stripped of the component's name); a system-level binding goes
  through ``setResourcesHelper2``, which splits each name at its first dot. It ignores ``prefix``
  too.

The components are capitalised so that no part of a bound parameter's name equals its
component's name (:func:`check_names`): OMSimulator's ``validatePath`` drops such parts, so a
component ``scenario`` made ``scenario.scenario`` the name ``scenario.``, and OMSimulator failed
with ``Unknown signal "model.root.scenario."`` and a segmentation fault at instantiation (measured
at b3cd458 with the system-level binding this module wrote until then).

The connections are :func:`quadfmu.interop.container.links` — the same list the container FMU is built
from: every input is fed by the one output of another FMU with the same name and type, the
controller's pose and rates by the sensor's ``measured.<name>``.
The archive is deterministic: fixed entry order and time stamps, no generation date.

fmpy's SSP master (``fmpy.ssp.simulation.simulate_ssp``, fmpy 0.3.32, read from its source)
  * validates the .ssd against the SSP 1.0 schema it ships (so does :func:`validate`, with the
    same XSDs, for the .ssd and every .ssv);
  * sets every connector's value to 0.0, instantiates each FMU and applies the ``parameter_set``
    argument only, by name ``<component>.<variable>`` (``set_parameters``) — it reads the .ssd's
    parameter bindings, the components' as well as the system's (``fmpy.ssp.ssd._handle_element``,
    the .ssv from the archive), but does not apply them, so :func:`simulate` passes
    :func:`bound_parameters`, every component's .ssv with its names prefixed by the component's;
    and it sets a Boolean from ``value != 0.0``, so the string ``"false"`` of an .ssv would become
    true: :func:`simulate` hands it numbers;
  * then, at each step t_k (``time += step_size`` while ``time < stop_time``): for each component
    in document order set its input connectors' values, ``fmi2DoStep(t_k, h)``, read its output
    connectors; only after all components have stepped are the connections applied. That is a
    Jacobi master: every FMU sees the others' outputs of the previous step. For this loop
      - the sensor gets the plant's pose y_k; the controller gets the sensor's measurement of
        y_{k-1} (read after the sensor's previous step) and the scenario's r(t_k): **one step of
        delay** on the measured pose, which the fmpy loop and the container do not have;
      - the plant gets the command u_{k-1} read after the controller's previous step (the
        controller holds the command of its step, zero-order hold): **one step of delay** on the
        command, where the two-FMU loop (plant → controller → plant) applies u_k; and on the
        first step the plant gets thrust 0 and the controller a zero reference (the connectors'
        0.0, not the FMUs' initial outputs; a zero pose on its first two steps);
      - the plant gets d(t_k) and the scenario samples y_k against r(t_k) with the command the
        plant applies, u_{k-1}: its ISE is the delayed loop's ISE.
    Result row k (``time`` = t_k) holds the connector values read *after* the step, at t_{k+1}.
"""

from __future__ import annotations

import argparse
import io
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path
from typing import Any, Mapping, Sequence

import fmpy

from .container import METRICS, ROLES, SCENARIO_FMU, links
from ..names import CONTROLLER_FMU, PLANT_FMU, SENSOR_FMU, SENSOR_SEED, SENSOR_SIGMAS
from ..paths import default_fmu_dir

LOOP = "QuadrotorLoop"
SSD = "SystemStructure.ssd"

NS = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}

#: Components in document order (= fmpy's stepping order; irrelevant to a Jacobi master): the
#: name of each (the short roles of quadfmu.interop.container, capitalised: see the module
#: docstring) and the FMU it instantiates.
COMPONENTS: tuple[tuple[str, str], ...] = (
    ("Scenario", SCENARIO_FMU), ("Sensor", SENSOR_FMU), ("Controller", CONTROLLER_FMU),
    ("Plant", PLANT_FMU),
)

#: Each component's parameter-value file inside the archive, bound on that component.
SSVS: Mapping[str, str] = {name: f"resources/{name}.ssv" for name, _ in COMPONENTS}

#: The parts of the path OMSimulator's Python SSP layer maps a component to
#: (``model.root.<Component>``, ``InstantiatedModel.__init__``): ``validatePath`` drops a part of a
#: bound name equal to any of them, or to the component's name.
OMS_PATH = ("model", "root")

#: The parameters the .ssv binds, at the FMUs' start values: what selects the experiment (the
#: scenario, its disturbance, the pose noise, the law) and what must agree between the FMUs (the
#: controller's nominal mass, gravity and actuator model with the plant's vehicle and input mode).
SSV_PARAMETERS: Mapping[str, tuple[str, ...]] = {
    "Scenario": ("scenario", "disturbance", "disturbance_gain"),
    "Sensor": SENSOR_SIGMAS[:6] + (SENSOR_SEED,),
    "Controller": ("controller", "mass", "g", "allocation"),
    "Plant": ("m", "g", "input_mode"),
}

#: Connector types an SSP 1.0 connector of this loop may have (FMI type → ssc element).
CONNECTOR_TYPES = ("Real", "Integer", "Boolean")

#: Default experiment of the .ssd.
START_TIME, STOP_TIME = 0.0, 40.0

_FIXED_ZIP_TIME = (1980, 1, 1, 0, 0, 0)

for _prefix, _uri in NS.items():
    ET.register_namespace(_prefix, _uri)


def _q(tag: str) -> str:
    prefix, _, name = tag.partition(":")
    return f"{{{NS[prefix]}}}{name}"


def _sub(parent: ET.Element, tag: str, **attrs: str) -> ET.Element:
    return ET.SubElement(parent, _q(tag), attrs)


def _xml(root: ET.Element) -> bytes:
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="UTF-8", xml_declaration=True) + b"\n"


def _literal(kind: str, value: Any) -> str:
    """An FMI/XSD literal of ``value`` (start values as fmpy reads them are strings or numbers)."""
    if kind == "Boolean":
        return "true" if str(value).lower() in ("true", "1") else "false"
    if kind == "Integer":
        return str(int(value))
    return repr(float(value))


# --------------------------------------------------------------------------- description
def _units(parent: ET.Element, names: set[str], units: Mapping[str, Any]) -> None:
    """``ssc:Unit`` elements for ``names``, with the base units of the FMUs' UnitDefinitions."""
    for unit_name in sorted(names):
        base = units[unit_name].baseUnit
        attrs = {k: str(getattr(base, k)) for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
                 if getattr(base, k)}
        if base.factor != 1.0:
            attrs["factor"] = repr(base.factor)
        if base.offset != 0.0:
            attrs["offset"] = repr(base.offset)
        ET.SubElement(ET.SubElement(parent, _q("ssc:Unit"), {"name": unit_name}), _q("ssc:BaseUnit"), attrs)


def _descriptions(fmu_dir: Path) -> dict[str, Any]:
    out = {}
    for _, model in COMPONENTS:
        path = fmu_dir / f"{model}.fmu"
        if not path.is_file():
            raise FileNotFoundError(f"FMU not found: {path} (run ./build-fmu)")
        out[model] = fmpy.read_model_description(str(path))
    return out


def check_names(component: str, variable: str) -> None:
    """Refuse a bound name ``variable`` of ``component`` of which a part equals a part of the path
    OMSimulator maps it under (``model.root.<component>``) or the system's name: OMSimulator's
    Python SSP layer would drop that part (module docstring)."""
    clash = set(variable.split(".")) & {LOOP, component, *OMS_PATH}
    if clash:
        raise ValueError(f"the SSP would bind {variable} on {component}, whose part "
                         f"{sorted(clash)[0]!r} repeats its path "
                         f"{'.'.join(OMS_PATH)}.{component} or {LOOP}: OMSimulator "
                         f"drops such parts (rename the component)")


def _parameter_set(component: str, model: str, variables: Mapping[str, Any],
                   units: Mapping[str, Any]) -> bytes:
    """The .ssv of ``component``: :data:`SSV_PARAMETERS` at the FMU's start values, bare names."""
    ssv = ET.Element(_q("ssv:ParameterSet"), {"version": "1.0", "name": f"{component} parameters"})
    params = _sub(ssv, "ssv:Parameters")
    for var_name in SSV_PARAMETERS[component]:
        v = variables.get(var_name)
        if v is None or v.causality != "parameter":
            raise ValueError(f"{model} has no parameter {var_name!r} (quadfmu.interop.ssp.SSV_PARAMETERS)")
        if v.type not in CONNECTOR_TYPES:
            raise ValueError(f"{model}.{var_name} is of type {v.type}")
        check_names(component, var_name)
        p = _sub(params, "ssv:Parameter", name=var_name)
        attrs = {"value": _literal(v.type, v.start)}
        if v.type == "Real" and v.unit:
            attrs["unit"] = v.unit
        _sub(p, f"ssv:{v.type}", **attrs)
    ssv_units = {el.get("unit") for el in params.iter(_q("ssv:Real")) if el.get("unit")}
    if ssv_units:
        _units(_sub(ssv, "ssv:Units"), ssv_units, units)
    return _xml(ssv)


def system_structure(fmu_dir: Path) -> tuple[bytes, dict[str, bytes]]:
    """(SystemStructure.ssd, {component: its .ssv}) of the FMUs in ``fmu_dir``."""
    mds = _descriptions(fmu_dir)
    variables = {model: {v.name: v for v in md.modelVariables} for model, md in mds.items()}
    wiring = links({model: list(vs.values()) for model, vs in variables.items()})
    name_of = {model: name for name, model in COMPONENTS}
    if {name.lower(): model for name, model in COMPONENTS} != dict(ROLES):
        raise RuntimeError("quadfmu.interop.ssp.COMPONENTS and quadfmu.interop.container.ROLES disagree")

    # Connectors of each component: its connected inputs and outputs, in value-reference order,
    # and the scenario's metrics.
    used: dict[str, set[str]] = {model: set() for _, model in COMPONENTS}
    for src, out, dst, inp in wiring:
        used[src].add(out)
        used[dst].add(inp)
    used[SCENARIO_FMU].update(m for m in (*METRICS, "peak_thrust") if m in variables[SCENARIO_FMU])

    units: dict[str, Any] = {}
    for md in mds.values():
        for u in md.unitDefinitions:
            units.setdefault(u.name, u)

    root = ET.Element(_q("ssd:SystemStructureDescription"),
                      {"version": "1.0", "name": LOOP, "generationTool": "quadfmu.interop.ssp",
                       "description": "QuadrotorScenario -> QuadrotorController <-> "
                                      "QuadrotorSensor <-> QuadrotorPlant"})
    system = _sub(root, "ssd:System", name=LOOP,
                  description="the paper scenario closed loop; connections as QuadrotorLoop.fmu")
    elements = _sub(system, "ssd:Elements")
    used_units: set[str] = set()
    for name, model in COMPONENTS:
        comp = _sub(elements, "ssd:Component", name=name, type="application/x-fmu-sharedlibrary",
                    source=f"resources/{model}.fmu")
        connectors = _sub(comp, "ssd:Connectors")
        for v in sorted((variables[model][n] for n in used[model]), key=lambda v: v.valueReference):
            if v.type not in CONNECTOR_TYPES:
                raise ValueError(f"{model}.{v.name} is of type {v.type}: the SSP takes "
                                 f"{', '.join(CONNECTOR_TYPES)} connectors only")
            conn = _sub(connectors, "ssd:Connector", name=v.name, kind=v.causality)
            attrs = {}
            if v.type == "Real" and v.unit:
                attrs["unit"] = v.unit
                used_units.add(v.unit)
            _sub(conn, f"ssc:{v.type}", **attrs)
        # after the connectors (the XSD's order: Connectors, ElementGeometry, ParameterBindings)
        bindings = _sub(comp, "ssd:ParameterBindings")
        _sub(bindings, "ssd:ParameterBinding", source=SSVS[name])
    connections = _sub(system, "ssd:Connections")
    for src, out, dst, inp in wiring:
        _sub(connections, "ssd:Connection", startElement=name_of[src], startConnector=out,
             endElement=name_of[dst], endConnector=inp)
    if used_units:
        _units(_sub(root, "ssd:Units"), used_units, units)
    _sub(root, "ssd:DefaultExperiment", startTime=repr(START_TIME), stopTime=repr(STOP_TIME))

    ssvs = {name: _parameter_set(name, model, variables[model], units) for name, model in COMPONENTS}
    return _xml(root), ssvs


def build_ssp(fmu_dir: Path | None = None, out: Path | None = None) -> Path:
    """Write ``QuadrotorLoop.ssp`` (default ``<fmu_dir>/QuadrotorLoop.ssp``); return its path."""
    fmu_dir = Path(fmu_dir or default_fmu_dir())
    out = Path(out or fmu_dir / f"{LOOP}.ssp")
    ssd, ssvs = system_structure(fmu_dir)
    files = [(SSD, ssd)] + [(SSVS[name], ssvs[name]) for name, _ in COMPONENTS]
    files += [(f"resources/{model}.fmu", (fmu_dir / f"{model}.fmu").read_bytes()) for _, model in COMPONENTS]
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as z:
        for name, data in files:
            info = zipfile.ZipInfo(name, date_time=_FIXED_ZIP_TIME)
            # The FMUs are zip archives already: stored, so a tool can read them in place.
            info.compress_type = zipfile.ZIP_STORED if name.endswith(".fmu") else zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            info.create_system = 3
            z.writestr(info, data, compresslevel=9 if info.compress_type == zipfile.ZIP_DEFLATED else None)
    tmp = out.with_suffix(".ssp.tmp")
    tmp.write_bytes(buffer.getvalue())
    tmp.replace(out)
    return out


# --------------------------------------------------------------------------- checks and runs
def validate(path: Path | str) -> None:
    """Validate the archive's .ssd and every .ssv against the SSP 1.0 XSDs fmpy ships.

    Raises ValueError with the schema's messages.
    """
    from lxml import etree

    schema_dir = Path(fmpy.__file__).parent / "ssp" / "schema"
    schemas = {"ssd": "SystemStructureDescription.xsd", "ssv": "SystemStructureParameterValues.xsd"}
    with zipfile.ZipFile(path) as z:
        names = [SSD] + sorted(n for n in z.namelist() if n.endswith(".ssv"))
        for name in names:
            schema = etree.XMLSchema(file=str(schema_dir / schemas[name.rsplit(".", 1)[1]]))
            doc = etree.parse(io.BytesIO(z.read(name)))
            if not schema.validate(doc):
                raise ValueError(f"{name}: " + "; ".join(
                    f"line {e.line}: {e.message}" for e in schema.error_log))


def bound_parameters(path: Path | str):
    """The .ssd's parameter bindings as one fmpy ParameterSet for ``simulate_ssp``, values as numbers.

    fmpy applies a parameter named ``<component>.<variable>`` to that component
    (``fmpy.ssp.simulation.set_parameters``), so a component's binding contributes its names
    prefixed by the component's name (and by the binding's ``prefix`` attribute, SSP 1.0's
    prepended prefix, if any); a system-level binding, if there were one, its names as they are,
    after the components' so that it takes precedence (SSP 1.0: "bindings at a system level take
    precedence over bindings at a sub-system or component level"; fmpy sets them in order).
    fmpy's ``set_value`` converts with ``float(value)`` / ``int(value)`` / ``value != 0.0``, so a
    Boolean must arrive as 1.0 or 0.0 (the .ssv's literal ``"false"`` would be set as true).
    Parameter mappings and nested systems, which this archive has none of, are refused.
    """
    from fmpy.ssp.ssd import Component, ParameterSet, read_ssd

    ssd = read_ssd(str(path))
    merged = ParameterSet(name=f"{LOOP} bound parameters")

    def add(owner: str, scope: str, bindings) -> None:
        for binding in bindings:
            if binding.parameterMapping:
                raise ValueError(f"{owner}: parameter mappings are not supported here")
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    if p.type == "Boolean":
                        p.value = 1.0 if str(p.value).lower() in ("true", "1") else 0.0
                    elif p.type not in CONNECTOR_TYPES:
                        raise ValueError(f"parameter {p.name} of type {p.type} is not supported here")
                    p.name = scope + (binding.prefix or "") + p.name
                    merged.parameters.append(p)

    for element in ssd.system.elements:
        if not isinstance(element, Component):
            raise ValueError(f"{element.name}: only FMU components are supported here")
        add(element.name, f"{element.name}.", element.parameterBindings)
    add(ssd.system.name, "", ssd.system.parameterBindings)
    return merged


def simulate(path: Path | str | None = None, stop_time: float = STOP_TIME, step_size: float = 1e-3):
    """Run the SSP in fmpy's SSP master with its bound parameters; fmpy's structured result."""
    from fmpy.ssp.simulation import simulate_ssp

    path = Path(path or default_fmu_dir() / f"{LOOP}.ssp")
    return simulate_ssp(str(path), start_time=START_TIME, stop_time=stop_time, step_size=step_size,
                        parameter_set=bound_parameters(path))


# --------------------------------------------------------------------------- CLI
def main(argv: Sequence[str] | None = None) -> int:
    """``python -m quadfmu.interop.ssp [--fmu-dir DIR] [--out SSP]``: build QuadrotorLoop.ssp."""
    parser = argparse.ArgumentParser(prog="python -m quadfmu.interop.ssp", description=main.__doc__)
    parser.add_argument("--fmu-dir", type=Path, default=None, help="folder of the four FMUs (target/fmu)")
    parser.add_argument("--out", type=Path, default=None, help="archive to write (<fmu-dir>/QuadrotorLoop.ssp)")
    args = parser.parse_args(argv)
    try:
        path = build_ssp(args.fmu_dir, args.out)
        validate(path)
    except (OSError, ValueError) as exc:
        print(f"quadfmu.interop.ssp: {exc}", file=sys.stderr)
        return 1
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
