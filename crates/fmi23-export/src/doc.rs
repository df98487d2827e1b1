//! `documentation/index.html`, written with the same XML writer as `modelDescription.xml`: an
//! XHTML page (well-formed XML, so any XML or HTML parser reads it) of the model's description,
//! its hand-written sections ([`Model::DOCUMENTATION`]), its parameters grouped by name prefix
//! and the whole variable table, all generated from the variable table.

use quick_xml::events::{BytesText, Event};
use quick_xml::Reader;

use super::instance::type_name;
use super::model::{Causality, Model, Variable};
use super::xml::{
    check_table, dependency_indices, initial_unknown_of, is_derivative, start_value,
    variability_attr, Xml, XmlError,
};

const STYLE: &str = "body{font-family:sans-serif;max-width:72em;margin:1em auto;padding:0 1em}\
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #999;padding:2px 6px;\
vertical-align:top}th{background:#eef3fb}code,pre{font-family:monospace}pre{background:#f6f6f6;\
padding:0.5em;overflow-x:auto}svg{max-width:100%;height:auto}";

/// Refuses an XHTML fragment that is not well-formed (unbalanced or mismatched tags, bad
/// entities), naming the section.
fn check_fragment(id: &str, body: &str) -> Result<(), XmlError> {
    let wrapped = format!("<div>{body}</div>");
    let mut reader = Reader::from_str(&wrapped);
    loop {
        match reader.read_event() {
            Ok(Event::Eof) => return Ok(()),
            Ok(Event::GeneralRef(r)) => {
                // Only XML's own entities and character references: `&nbsp;` is not XHTML.
                let known = matches!(&*r, "lt" | "gt" | "amp" | "apos" | "quot");
                if !known && !matches!(r.resolve_char_ref(), Ok(Some(_))) {
                    return Err(XmlError(format!(
                        "documentation section {id}: entity &{}; is not XML's",
                        &*r
                    )));
                }
            }
            Ok(_) => {}
            Err(e) => {
                return Err(XmlError(format!(
                    "documentation section {id} is not well-formed XHTML: {e}"
                )))
            }
        }
    }
}

fn is_parameter<M>(v: &Variable<M>) -> bool {
    matches!(
        v.causality,
        Causality::Parameter | Causality::CalculatedParameter
    )
}

/// The group index of parameter `name`: `0` for the other parameters, `i + 1` for group `i`.
fn group_of(groups: &[(&str, &str)], name: &str) -> usize {
    groups
        .iter()
        .position(|(prefix, _)| name.starts_with(prefix))
        .map_or(0, |i| i + 1)
}

fn variable_table<'a, M: Model>(
    x: &mut Xml,
    vars: impl Iterator<Item = &'a Variable<M>>,
    default: &M,
) -> Result<(), XmlError> {
    x.start("table", &[])?;
    x.start("thead", &[])?;
    x.start("tr", &[])?;
    for h in [
        "#",
        "Name",
        "Type",
        "Causality",
        "Variability",
        "Unit",
        "Start",
        "Description",
    ] {
        x.text("th", &[], h)?;
    }
    x.end("tr")?;
    x.end("thead")?;
    x.start("tbody", &[])?;
    for v in vars {
        x.start("tr", &[])?;
        x.text("td", &[], &v.vr.to_string())?;
        x.text("td", &[], v.name)?;
        x.text("td", &[], type_name(&v.access))?;
        x.text("td", &[], v.causality.name())?;
        x.text("td", &[], variability_attr(v.variability))?;
        x.text("td", &[], v.unit.unwrap_or(""))?;
        x.text("td", &[], start_value(v, default).as_deref().unwrap_or(""))?;
        x.text("td", &[], v.description)?;
        x.end("tr")?;
    }
    x.end("tbody")?;
    x.end("table")
}

/// Parameters an Initialization Mode dependency cell names one by one; above this, it counts
/// them (modelDescription.xml lists every one).
const LISTED_PARAMETERS: usize = 8;

/// One row of the dependency table: unknowns (in declaration order) that share the same
/// dependencies, and those dependencies by name.
struct DependencyRow {
    unknowns: Vec<&'static str>,
    /// `<Outputs>`: the inputs at communication points (`<Derivatives>`: the inputs and states
    /// of a state derivative); None for a calculated parameter.
    step: Option<Vec<&'static str>>,
    /// `<InitialUnknowns>`: the inputs, then the parameters, in Initialization Mode; None for
    /// an output that is not an initial unknown.
    init: Option<(Vec<&'static str>, Vec<&'static str>)>,
}

/// What groups unknowns into one row: their step and Initialization Mode dependencies, as
/// indices (None: not an output, not an initial unknown).
type DependencyKey = (Option<Vec<usize>>, Option<Vec<usize>>);

/// The ModelStructure of `M` by name: its outputs and calculated parameters, those with the
/// same dependencies in one row, rows in the order of their first unknown.
fn dependency_rows<M: Model>() -> Vec<DependencyRow> {
    let vars = M::variables();
    let names =
        |idx: Vec<usize>| -> Vec<&'static str> { idx.into_iter().map(|i| vars[i].name).collect() };
    let mut keys: Vec<DependencyKey> = Vec::new();
    let mut rows: Vec<DependencyRow> = Vec::new();
    let states = M::CONTINUOUS_STATES;
    for v in vars {
        let output = v.causality == Causality::Output;
        let derivative = is_derivative(v, states);
        let initial = initial_unknown_of(v, states);
        if !output && !initial {
            continue;
        }
        // A derivative's knowns are the inputs and the states it depends on (<Derivatives>).
        let step = (output || derivative).then(|| dependency_indices(vars, v.dependencies.step));
        let init = initial.then(|| dependency_indices(vars, v.dependencies.init));
        let key = (step, init);
        if let Some(i) = keys.iter().position(|k| *k == key) {
            rows[i].unknowns.push(v.name);
            continue;
        }
        let init = key.1.clone().map(|idx| {
            let (inputs, params): (Vec<usize>, Vec<usize>) = idx
                .into_iter()
                .partition(|&i| vars[i].causality == Causality::Input);
            (names(inputs), names(params))
        });
        rows.push(DependencyRow {
            unknowns: vec![v.name],
            step: key.0.clone().map(names),
            init,
        });
        keys.push(key);
    }
    rows
}

/// The step cell's text: the inputs, or why there are none.
fn step_text(step: &Option<Vec<&str>>) -> String {
    match step {
        None => "— (a calculated parameter)".into(),
        Some(s) if s.is_empty() => "none (no direct feedthrough)".into(),
        Some(s) => s.join(" "),
    }
}

/// The Initialization Mode cell's parts: the names it lists, and a count of the parameters it
/// does not list (0 when it lists them all).
fn init_parts(
    init: &Option<(Vec<&'static str>, Vec<&'static str>)>,
) -> Option<(Vec<&'static str>, usize)> {
    init.as_ref().map(|(inputs, params)| {
        if params.len() <= LISTED_PARAMETERS {
            (inputs.iter().chain(params).copied().collect(), 0)
        } else {
            (inputs.clone(), params.len())
        }
    })
}

/// The Initialization Mode cell's text without the names (`none`, `+ N parameters`, ...).
fn init_note(listed: &[&str], counted: usize) -> String {
    match (listed.is_empty(), counted) {
        (true, 0) => "none".into(),
        (_, 0) => String::new(),
        (true, n) => format!("{n} parameters (modelDescription.xml lists them)"),
        (false, n) => format!("and {n} parameters (modelDescription.xml lists them)"),
    }
}

/// What the dependency table says, above it (the same in HTML and Markdown).
const DEPENDENCY_INTRO: &str = "Generated from the variable table, as modelDescription.xml's \
ModelStructure. At communication points (Outputs): the inputs whose value reaches the output \
without a step (direct feedthrough); none means the output changes only in fmi2DoStep, so a \
master may read it before setting the inputs. In Initialization Mode (InitialUnknowns): the \
inputs and parameters the output is computed from until fmi2ExitInitializationMode. For a \
Model Exchange model, the state derivatives der(...) are listed too, with the inputs and states \
they depend on (Derivatives); an output that is a continuous state also depends on that state \
itself, which modelDescription.xml lists and this table leaves out.";

fn dependency_section<M: Model>(x: &mut Xml) -> Result<(), XmlError> {
    x.start("section", &[("id", "dependencies")])?;
    x.text("h2", &[], "Output dependencies (ModelStructure)")?;
    x.text("p", &[], DEPENDENCY_INTRO)?;
    x.start("table", &[])?;
    x.start("thead", &[])?;
    x.start("tr", &[])?;
    for h in [
        "Outputs",
        "At communication points",
        "In Initialization Mode",
    ] {
        x.text("th", &[], h)?;
    }
    x.end("tr")?;
    x.end("thead")?;
    x.start("tbody", &[])?;
    for row in dependency_rows::<M>() {
        x.start("tr", &[("class", "dependencies")])?;
        x.start("td", &[])?;
        x.text("code", &[], &row.unknowns.join(" "))?;
        x.end("td")?;
        x.start("td", &[])?;
        match &row.step {
            Some(s) if !s.is_empty() => x.text("code", &[], &s.join(" "))?,
            _ => x.text("span", &[], &step_text(&row.step))?,
        }
        x.end("td")?;
        x.start("td", &[])?;
        match init_parts(&row.init) {
            None => x.text("span", &[], "— (not an initial unknown)")?,
            Some((listed, counted)) => {
                if !listed.is_empty() {
                    x.text("code", &[], &listed.join(" "))?;
                }
                let note = init_note(&listed, counted);
                if !note.is_empty() {
                    x.text("span", &[], &note)?;
                }
            }
        }
        x.end("td")?;
        x.end("tr")?;
    }
    x.end("tbody")?;
    x.end("table")?;
    x.end("section")
}

/// The HTML documentation page of model `M`.
pub fn documentation<M: Model>() -> Result<String, XmlError> {
    check_table::<M>()?;
    let doc = &M::DOCUMENTATION;
    for s in doc.sections {
        check_fragment(s.id, s.body)?;
    }
    let default = M::default();
    let mut x = Xml::new();
    x.event(Event::DocType(BytesText::from_escaped("html")))?;
    x.start(
        "html",
        &[("xmlns", "http://www.w3.org/1999/xhtml"), ("lang", "en")],
    )?;
    x.start("head", &[])?;
    x.empty("meta", &[("charset", "utf-8")])?;
    x.text("title", &[], M::MODEL_IDENTIFIER)?;
    x.text("style", &[], STYLE)?;
    x.end("head")?;
    x.start("body", &[])?;
    x.text("h1", &[], M::MODEL_IDENTIFIER)?;
    x.text("p", &[], M::DESCRIPTION)?;
    x.text(
        "p",
        &[],
        &format!("FMI 2.0 co-simulation, GUID {}", M::GUID),
    )?;
    // Contents.
    let groups = doc.parameter_groups;
    let params = || M::variables().iter().filter(|v| is_parameter(v));
    let used: Vec<usize> = (0..=groups.len())
        .filter(|&g| params().any(|v| group_of(groups, v.name) == g))
        .collect();
    let group_id = |g: usize| format!("parameters-{g}");
    let group_title = |g: usize| {
        if g == 0 {
            doc.other_parameters
        } else {
            groups[g - 1].1
        }
    };
    x.start("nav", &[])?;
    x.start("ul", &[])?;
    for s in doc.sections {
        x.start("li", &[])?;
        x.text("a", &[("href", &format!("#{}", s.id))], s.title)?;
        x.end("li")?;
    }
    x.start("li", &[])?;
    x.text(
        "a",
        &[("href", "#dependencies")],
        "Output dependencies (ModelStructure)",
    )?;
    x.end("li")?;
    x.start("li", &[])?;
    x.text("a", &[("href", "#parameters")], "Parameters")?;
    x.start("ul", &[])?;
    for &g in &used {
        x.start("li", &[])?;
        x.text(
            "a",
            &[("href", &format!("#{}", group_id(g)))],
            group_title(g),
        )?;
        x.end("li")?;
    }
    x.end("ul")?;
    x.end("li")?;
    x.start("li", &[])?;
    x.text("a", &[("href", "#variables")], "All variables")?;
    x.end("li")?;
    x.end("ul")?;
    x.end("nav")?;
    for s in doc.sections {
        x.start("section", &[("id", s.id)])?;
        x.text("h2", &[], s.title)?;
        x.event(Event::Text(BytesText::from_escaped(s.body)))?;
        x.end("section")?;
    }
    dependency_section::<M>(&mut x)?;
    x.start("section", &[("id", "parameters")])?;
    x.text("h2", &[], "Parameters")?;
    for &g in &used {
        let id = group_id(g);
        x.start("section", &[("id", &id), ("class", "parameter-group")])?;
        x.text("h3", &[], group_title(g))?;
        variable_table(
            &mut x,
            params().filter(|v| group_of(groups, v.name) == g),
            &default,
        )?;
        x.end("section")?;
    }
    x.end("section")?;
    x.start("section", &[("id", "variables")])?;
    x.text("h2", &[], "All variables")?;
    variable_table(&mut x, M::variables().iter(), &default)?;
    x.end("section")?;
    x.end("body")?;
    x.end("html")?;
    x.finish()
}

/// The variable table of model `M` as a Markdown section (for `docs/interface.md`).
pub fn markdown<M: Model>() -> Result<String, XmlError> {
    use core::fmt::Write as _;
    check_table::<M>()?;
    let default = M::default();
    let mut s = String::new();
    let cell = |t: &str| t.replace('|', "\\|");
    // Writing to a String cannot fail.
    let _ = writeln!(s, "## {}\n\n{}\n", M::MODEL_IDENTIFIER, M::DESCRIPTION);
    let _ = writeln!(s, "GUID `{}`\n", M::GUID);
    s.push_str("| vr | name | type | causality | variability | unit | start | description |\n");
    s.push_str("|---:|---|---|---|---|---|---|---|\n");
    for v in M::variables() {
        let _ = writeln!(
            s,
            "| {} | `{}` | {} | {} | {} | {} | {} | {} |",
            v.vr,
            v.name,
            type_name(&v.access),
            v.causality.name(),
            variability_attr(v.variability),
            v.unit.unwrap_or(""),
            start_value(v, &default).as_deref().unwrap_or(""),
            cell(v.description)
        );
    }
    let _ = writeln!(
        s,
        "\n### {} output dependencies (ModelStructure)\n\n{DEPENDENCY_INTRO}\n",
        M::MODEL_IDENTIFIER
    );
    s.push_str("| outputs | at communication points | in Initialization Mode |\n");
    s.push_str("|---|---|---|\n");
    let code = |names: &[&str]| names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>();
    for row in dependency_rows::<M>() {
        let step = match &row.step {
            Some(names) if !names.is_empty() => code(names).join(" "),
            _ => step_text(&row.step),
        };
        let init = match init_parts(&row.init) {
            None => "— (not an initial unknown)".to_string(),
            Some((listed, counted)) => {
                let mut parts = code(&listed);
                let note = init_note(&listed, counted);
                if !note.is_empty() {
                    parts.push(note);
                }
                parts.join(" ")
            }
        };
        let _ = writeln!(s, "| {} | {step} | {init} |", code(&row.unknowns).join(" "));
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fragments_must_be_well_formed() {
        assert!(check_fragment("a", "<p>x <code>y</code></p><svg><g/></svg>").is_ok());
        for bad in ["<p>x", "<p>x</q>", "<p>a &nbsp; b</p>", "</p>"] {
            let e = check_fragment("sec", bad).expect_err(bad);
            assert!(e.0.contains("sec"), "{}", e.0);
        }
    }

    #[test]
    fn groups_take_the_first_matching_prefix() {
        let g = [("x.", "X"), ("x.td.", "never"), ("limits.", "L")];
        assert_eq!(group_of(&g, "x.td.r1"), 1);
        assert_eq!(group_of(&g, "limits.tilt_max"), 3);
        assert_eq!(group_of(&g, "mass"), 0);
        assert_eq!(group_of(&g, "xx"), 0);
    }
}
