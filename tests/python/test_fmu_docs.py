"""documentation/index.html inside each packaged FMU (crates/fmi23-export/src/doc.rs, src/models/doc.rs).

* well-formed XHTML (parsed by a strict XML parser), in the XHTML namespace;
* embeds the wiring diagram generated from the loop's one connection list
  (quadfmu.interop.container.links via quadfmu.interop.wiring), and that diagram is the committed
  docs/img/wiring.svg; the README's wiring table is generated from the same list;
* lists every parameter of the FMU's modelDescription.xml, in its group (the controller's
  ``<c>.*`` parameters under "Channel <c>");
* every variable the hand-written text names exists; the controller's symbol table maps each
  law's symbols to the right parameters;
* has the sampling and status sections.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import fmpy
import pytest

from quadfmu.interop.container import ORDER
from quadfmu.names import CHANNELS, CONTROLLER_FMU, PLANT_FMU
from quadfmu.interop.wiring import README, SVG_PATH, grouped, loop_links, readme_table, wiring_svg, wiring_table

X = "{http://www.w3.org/1999/xhtml}"
SVG = "{http://www.w3.org/2000/svg}"

#: The controller's law symbols and the parameters (per channel) each must map to.
SYMBOLS = {
    "r": ("td.r1", "td.r2"), "h0": ("td.h0",), "ωo": ("omega_o",), "b0": ("b0",),
    "α": ("alpha",), "β": ("beta",), "m/n": ("m", "n"), "p/q": ("p", "q"),
    "k1": ("k1",), "k2": ("k2",), "δ": ("delta",), "ωc": ("omega_c",),
    "kp": ("pid.kp",), "ki": ("pid.ki",), "kd": ("pid.kd",),
}


@pytest.fixture(scope="module")
def pages(fmu_dir) -> dict[str, tuple[str, ET.Element, dict]]:
    out = {}
    for model in ORDER:
        path = fmu_dir / f"{model}.fmu"
        if not path.is_file():
            pytest.skip(f"{path} absent: run ./build-fmu")
        with zipfile.ZipFile(path) as z:
            html = z.read("documentation/index.html").decode("utf-8")
        md = fmpy.read_model_description(str(path))
        out[model] = (html, ET.fromstring(html), {v.name: v for v in md.modelVariables})
    return out


def _text(el: ET.Element) -> str:
    return "".join(el.itertext())


def _section(root: ET.Element, id_: str) -> ET.Element:
    found = [s for s in root.iter(f"{X}section") if s.get("id") == id_]
    assert len(found) == 1, f"section {id_!r}: {len(found)} found"
    return found[0]


def test_pages_are_well_formed_xhtml(pages):
    for model, (html, root, _) in pages.items():
        assert html.startswith("<!DOCTYPE html>"), model
        assert root.tag == f"{X}html", model
        assert root.find(f"{X}body/{X}h1").text == model
        ids = [el.get("id") for el in root.iter() if el.get("id")]
        assert len(ids) == len(set(ids)), f"{model}: duplicate ids"
        for a in root.iter(f"{X}a"):  # every in-page link has its target
            assert a.get("href")[1:] in ids, (model, a.get("href"))


def test_each_page_embeds_the_generated_wiring_diagram(pages, fmu_dir):
    wiring = loop_links(fmu_dir)
    svg = wiring_svg(wiring)
    assert SVG_PATH.read_text() == svg, "docs/img/wiring.svg is stale: python -m quadfmu.interop.wiring"
    drawn_expected = {(a, b, " ".join(o for o, _ in pairs)) for (a, b), pairs in grouped(wiring).items()}
    for model, (html, root, _) in pages.items():
        assert svg.strip() in html, f"{model}: the diagram differs from docs/img/wiring.svg"
        svgs = list(_section(root, "wiring").iter(f"{SVG}svg"))
        assert len(svgs) == 1, model
        drawn = {(g.get("data-from"), g.get("data-to"), g.get("data-signals"))
                 for g in svgs[0].iter(f"{SVG}g") if g.get("class") == "link"}
        assert drawn == drawn_expected, model
        # every connection of the loop is drawn: 40 signals, each input fed once
        assert sum(len(s.split()) for *_, s in drawn) == len(wiring)


def test_readme_wiring_table_is_generated_from_the_connection_list(fmu_dir):
    assert readme_table(README.read_text()) == wiring_table(loop_links(fmu_dir)), \
        "README wiring table is stale: python -m quadfmu.interop.wiring"


def _groups(root: ET.Element) -> dict[str, list[str]]:
    """Parameter group title -> parameter names in its table."""
    out = {}
    for sec in _section(root, "parameters").iter(f"{X}section"):
        if sec.get("class") == "parameter-group":
            title = sec.find(f"{X}h3").text
            out[title] = [tr.findall(f"{X}td")[1].text for tr in sec.iter(f"{X}tr") if tr.findall(f"{X}td")]
    return out


def test_every_parameter_is_listed_once_in_its_group(pages):
    for model, (_, root, variables) in pages.items():
        groups = _groups(root)
        listed = [n for names in groups.values() for n in names]
        params = [n for n, v in variables.items() if v.causality in ("parameter", "calculatedParameter")]
        assert sorted(listed) == sorted(params), model
        if model == CONTROLLER_FMU:
            for c in CHANNELS:
                mine = groups[f"Channel {c}"]
                assert mine and all(n.startswith(f"{c}.") for n in mine), c
                assert len(mine) == len([n for n in params if n.startswith(f"{c}.")])
            assert all(n.startswith("limits.") for n in groups["Limits"])
            assert "controller" in next(iter(groups.values()))  # the law selector comes first
        if model == PLANT_FMU:
            assert all(n.startswith("init.") for n in groups["Initial state"])


def _names(text: str) -> list[str]:
    return [text.replace("<c>", c) for c in CHANNELS] if "<c>" in text else [text]


def test_every_variable_the_text_names_exists(pages):
    for model, (_, root, variables) in pages.items():
        refs = [el.text for el in root.iter(f"{X}code") if el.get("class") == "var"]
        assert refs, model
        for ref in refs:
            for name in _names(ref):
                assert name in variables, f"{model}: the documentation names {name!r}, no such variable"


def test_controller_symbols_map_to_their_parameters(pages):
    _, root, _ = pages[CONTROLLER_FMU]
    rows = {}
    for tr in _section(root, "laws").iter(f"{X}tr"):
        if tr.get("class") == "symbol":
            symbol, params = tr.findall(f"{X}td")[:2]
            rows[symbol.text] = {el.text for el in params.iter(f"{X}code")}
    for symbol, suffixes in SYMBOLS.items():
        assert symbol in rows, f"symbol {symbol} is not in the table"
        for suffix in suffixes:
            assert f"<c>.{suffix}" in rows[symbol], (symbol, suffix, rows[symbol])


def test_sampling_and_status_sections(pages):
    for model, (_, root, _) in pages.items():
        sampling = _text(_section(root, "sampling"))
        status = _text(_section(root, "status"))
        for word in ("fmi2Discard", "fmi2Error", "fmi2Fatal"):
            assert word in status, (model, word)
        assert "fmi2DoStep" in sampling, model
        assert "feedthrough" in sampling, model
    assert "zero-order hold" in _text(_section(pages[CONTROLLER_FMU][1], "sampling"))
    assert "zero-order hold" in _text(_section(pages[PLANT_FMU][1], "sampling"))


def test_the_committed_svg_is_well_formed():
    root = ET.fromstring(Path(SVG_PATH).read_text())
    assert root.tag == f"{SVG}svg"


def test_each_page_states_the_frames_and_conventions(pages):
    """The conventions a wiring engineer must match, on every page (src/models/doc.rs)."""
    for model, (_, root, _) in pages.items():
        text = " ".join(_text(_section(root, "conventions")).split())
        for needle in ("z up", "x forward, y left, z up", "ZYX Euler angles",
                       "R = Rz(ψ)·Ry(θ)·Rx(φ)", "Rates are Euler-angle rates, not body rates",
                       "1 front right (+l/√2, −l/√2)", "2 rear right", "3 rear left",
                       "4 front left", "1 and 3 spin clockwise seen from above",
                       "reference − measurement", "ψ is not wrapped"):
            assert needle in text, (model, needle)


def _dependency_rows(root: ET.Element) -> list[tuple[list[str], list[str], list[str], int]]:
    """(outputs, step inputs, listed init dependencies, parameters counted) per table row."""
    rows = []
    for tr in _section(root, "dependencies").iter(f"{X}tr"):
        if tr.get("class") != "dependencies":
            continue
        cells = tr.findall(f"{X}td")
        names = [[n for c in cell.iter(f"{X}code") for n in c.text.split()] for cell in cells]
        note = " ".join(s.text for s in cells[2].iter(f"{X}span"))
        counted = re.search(r"(\d+) parameters \(", note)
        counted = int(counted.group(1)) if counted else 0
        rows.append((names[0], names[1], names[2], counted))
    return rows


def test_each_page_lists_every_output_dependency_of_the_model_structure(pages, fmu_dir):
    """The generated table says, by name, what modelDescription.xml's ModelStructure says."""
    for model, (_, root, variables) in pages.items():
        md = fmpy.read_model_description(str(fmu_dir / f"{model}.fmu"))
        order = list(variables)
        # An output that is a continuous state (the plant's, Model Exchange) also depends on
        # itself in the XML; the page says so once rather than in every row.
        step = {u.variable.name: [d.name for d in u.dependencies if d.name != u.variable.name]
                for u in md.outputs}
        init = {u.variable.name: [d.name for d in u.dependencies] for u in md.initialUnknowns}
        seen = []
        for outputs, inputs, listed, counted in _dependency_rows(root):
            for name in outputs:
                seen.append(name)
                if name in step:
                    assert inputs == sorted(step[name], key=order.index), (model, name)
                if name in init:
                    deps = init[name]
                    assert set(listed) <= set(deps), (model, name)
                    assert len(listed) + counted == len(deps), (model, name)
                    ins = [d for d in deps if variables[d].causality == "input"]
                    assert [n for n in listed if n in ins] == sorted(ins, key=order.index)
        assert sorted(seen) == sorted(set(step) | set(init)), model
        assert len(seen) == len(set(seen)), model
    # the plant and the scenario have no direct feedthrough, the sensor one input per output;
    # the plant's derivative rows name what <Derivatives> lists (inputs and states)
    plant_rows = _dependency_rows(pages[PLANT_FMU][1])
    assert all(not inputs for outs, inputs, _, _ in plant_rows if not outs[0].startswith("der("))
    md = fmpy.read_model_description(str(fmu_dir / f"{PLANT_FMU}.fmu"))
    order = list(pages[PLANT_FMU][2])
    derivatives = {u.variable.name: sorted((d.name for d in u.dependencies), key=order.index)
                   for u in md.derivatives}
    rows = {o: inputs for outs, inputs, _, _ in plant_rows for o in outs if o.startswith("der(")}
    assert rows == derivatives and len(rows) == 16
    sensor = _dependency_rows(pages["QuadrotorSensor"][1])
    assert all(outs == [f"measured.{i[0]}"] for outs, i, _, _ in sensor)
