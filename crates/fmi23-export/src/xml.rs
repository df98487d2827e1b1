//! `modelDescription.xml` generated from a model's variable table with quick-xml's writer.
//!
//! The output is deterministic (no generation date). Container elements that would be empty are
//! omitted, as the FMI 2.0 schema requires at least one child in each.

use core::fmt;

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

use super::instance::type_name;
use super::log::LOG_CATEGORIES;
use super::model::{
    Access, Causality, ContinuousState, Dependencies, Model, Names, Variability, Variable,
};
use super::units;

/// Default experiment of every exported model.
pub const START_TIME: f64 = 0.0;
pub const STOP_TIME: f64 = 40.0;
pub const STEP_SIZE: f64 = 1e-3;

/// A variable table that cannot be described, or a writer failure.
#[derive(Debug)]
pub struct XmlError(pub String);

impl fmt::Display for XmlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for XmlError {}

impl From<std::io::Error> for XmlError {
    fn from(e: std::io::Error) -> Self {
        XmlError(format!("XML writer: {e}"))
    }
}

/// A thin layer over quick-xml's [`Writer`].
pub(crate) struct Xml {
    w: Writer<Vec<u8>>,
}

impl Xml {
    pub(crate) fn new() -> Self {
        Xml {
            w: Writer::new_with_indent(Vec::new(), b' ', 2),
        }
    }

    fn element<'a>(name: &'a str, attrs: &[(&str, &str)]) -> BytesStart<'a> {
        let mut e = BytesStart::new(name);
        for &a in attrs {
            e.push_attribute(a);
        }
        e
    }

    pub(crate) fn event(&mut self, e: Event<'_>) -> Result<(), XmlError> {
        Ok(self.w.write_event(e)?)
    }

    pub(crate) fn decl(&mut self) -> Result<(), XmlError> {
        self.event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
    }

    pub(crate) fn start(&mut self, name: &str, attrs: &[(&str, &str)]) -> Result<(), XmlError> {
        self.event(Event::Start(Self::element(name, attrs)))
    }

    pub(crate) fn end(&mut self, name: &str) -> Result<(), XmlError> {
        self.event(Event::End(BytesEnd::new(name)))
    }

    pub(crate) fn empty(&mut self, name: &str, attrs: &[(&str, &str)]) -> Result<(), XmlError> {
        self.event(Event::Empty(Self::element(name, attrs)))
    }

    /// `<name attrs>text</name>` (also for empty text, as HTML needs).
    pub(crate) fn text(
        &mut self,
        name: &str,
        attrs: &[(&str, &str)],
        text: &str,
    ) -> Result<(), XmlError> {
        self.w
            .create_element(name)
            .with_attributes(attrs.iter().copied())
            .write_text_content(BytesText::new(text))?;
        Ok(())
    }

    pub(crate) fn finish(self) -> Result<String, XmlError> {
        let mut bytes = self.w.into_inner();
        bytes.push(b'\n');
        String::from_utf8(bytes).map_err(|e| XmlError(format!("XML writer produced {e}")))
    }
}

pub(crate) fn variability_attr(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The `initial` attribute the glue declares (None: no attribute, as for inputs).
pub(crate) fn initial_attr<M>(v: &Variable<M>) -> Option<&'static str> {
    match (v.causality, v.variability) {
        (Causality::Input, _) => None,
        (_, Variability::Constant) | (Causality::Parameter, _) => Some("exact"),
        _ => Some("calculated"),
    }
}

/// The start value of `v` on `M::default()`, if the XML declares one.
pub(crate) fn start_value<M: Model>(v: &Variable<M>, default: &M) -> Option<String> {
    if initial_attr(v) != Some("exact") && v.causality != Causality::Input {
        return None;
    }
    Some(match v.access {
        Access::Real { get, .. } => format!("{}", get(default)),
        Access::Integer { get, .. } => format!("{}", get(default)),
        Access::Boolean { get, .. } => format!("{}", get(default)),
    })
}

/// Check the variable table against the contract and the FMI 2.0 rules the XML relies on.
pub fn check_table<M: Model>() -> Result<(), XmlError> {
    let vars = M::variables();
    let default = M::default();
    let err = |v: &Variable<M>, m: &str| {
        Err(XmlError(format!(
            "{}: {}: {m}",
            M::MODEL_IDENTIFIER,
            v.name
        )))
    };
    for (i, v) in vars.iter().enumerate() {
        if v.vr as usize != i {
            return err(v, &format!("value reference {} at table index {i}", v.vr));
        }
        if v.name.is_empty() || v.name.chars().any(|c| c.is_whitespace() || c == '"') {
            return err(v, "invalid name");
        }
        if vars[..i].iter().any(|o| o.name == v.name) {
            return err(v, "duplicate name");
        }
        let real = matches!(v.access, Access::Real { .. });
        let ok = match (v.causality, v.variability) {
            (_, Variability::Continuous) if !real => false,
            (Causality::Parameter | Causality::CalculatedParameter, var) => {
                matches!(var, Variability::Fixed | Variability::Tunable)
            }
            (Causality::Input, var) => {
                matches!(var, Variability::Discrete | Variability::Continuous)
            }
            (Causality::Output, var) => !matches!(var, Variability::Fixed | Variability::Tunable),
            (Causality::Local, _) => true,
        };
        if !ok {
            return err(v, "invalid causality/variability combination");
        }
        let has_setter = match v.access {
            Access::Real { set, .. } => set.is_some(),
            Access::Integer { set, .. } => set.is_some(),
            Access::Boolean { set, .. } => set.is_some(),
        };
        if matches!(v.causality, Causality::Parameter | Causality::Input) && !has_setter {
            return err(v, "parameters and inputs need a setter");
        }
        if let Access::Real { get, .. } = v.access {
            if start_value(v, &default).is_some() && !get(&default).is_finite() {
                return err(v, "start value is not finite");
            }
        }
        if let Some(u) = v.unit {
            if !real {
                return err(v, "only Real variables have units");
            }
            units::base_unit(u)
                .map_err(|e| XmlError(format!("{}: {}: {e}", M::MODEL_IDENTIFIER, v.name)))?;
        }
        check_dependencies(vars, v, M::CONTINUOUS_STATES)
            .map_err(|e| XmlError(format!("{}: {}", M::MODEL_IDENTIFIER, e.0)))?;
    }
    check_states(vars, M::CONTINUOUS_STATES)
        .map_err(|e| XmlError(format!("{}: {}", M::MODEL_IDENTIFIER, e.0)))
}

/// The continuous states of a Model Exchange model name continuous Real variables of the table:
/// each state an output or a local, each derivative a local, none of them twice.
pub fn check_states<M>(vars: &[Variable<M>], states: &[ContinuousState]) -> Result<(), XmlError> {
    let continuous_real = |name: &str, causalities: &[Causality]| {
        vars.iter().any(|v| {
            v.name == name
                && matches!(v.access, Access::Real { .. })
                && v.variability == Variability::Continuous
                && causalities.contains(&v.causality)
        })
    };
    for (i, s) in states.iter().enumerate() {
        if !continuous_real(s.state, &[Causality::Output, Causality::Local]) {
            return Err(XmlError(format!(
                "continuous state {} is not a continuous Real output or local of the table",
                s.state
            )));
        }
        if !continuous_real(s.derivative, &[Causality::Local]) {
            return Err(XmlError(format!(
                "derivative {} of state {} is not a continuous Real local of the table",
                s.derivative, s.state
            )));
        }
        let names = [s.state, s.derivative];
        if states[..i]
            .iter()
            .any(|o| names.contains(&o.state) || names.contains(&o.derivative))
            || s.state == s.derivative
        {
            return Err(XmlError(format!(
                "continuous state {} or its derivative {} is named twice",
                s.state, s.derivative
            )));
        }
    }
    Ok(())
}

/// Whether `v` is the derivative of one of `states`.
pub(crate) fn is_derivative<M>(v: &Variable<M>, states: &[ContinuousState]) -> bool {
    states.iter().any(|s| s.derivative == v.name)
}

/// Whether `v` is one of `states`.
pub(crate) fn is_state<M>(v: &Variable<M>, states: &[ContinuousState]) -> bool {
    states.iter().any(|s| s.state == v.name)
}

/// Whether `v` is listed in `<InitialUnknowns>` as an output or a calculated parameter (FMI
/// 2.0 section 2.2.8: outputs with `initial = "approx"` or `"calculated"`, and calculated
/// parameters). A Model Exchange model's state derivatives are initial unknowns too
/// ([`initial_unknown_of`]); its states are outputs here, so already listed.
pub(crate) fn initial_unknown<M>(v: &Variable<M>) -> bool {
    (v.causality == Causality::Output && initial_attr(v) == Some("calculated"))
        || v.causality == Causality::CalculatedParameter
}

/// [`initial_unknown`], or a derivative of one of `states`.
pub(crate) fn initial_unknown_of<M>(v: &Variable<M>, states: &[ContinuousState]) -> bool {
    initial_unknown(v) || is_derivative(v, states)
}

/// A known of Initialization Mode: an input or a variable with `initial = "exact"`.
fn initial_known<M>(v: &Variable<M>) -> bool {
    v.causality == Causality::Input || initial_attr(v) == Some("exact")
}

/// The declared dependencies of `v` (in table `vars`, whose continuous states are `states`)
/// name variables of the table of the right kind: inputs at communication points (inputs and
/// states for a state derivative), knowns in Initialization Mode (inputs only for outputs,
/// parameters only for calculated parameters), and only for the unknowns of each list.
pub fn check_dependencies<M>(
    vars: &[Variable<M>],
    v: &Variable<M>,
    states: &[ContinuousState],
) -> Result<(), XmlError> {
    let fail = |m: String| Err(XmlError(format!("{}: {m}", v.name)));
    let deps = v.dependencies;
    let derivative = is_derivative(v, states);
    if v.causality != Causality::Output && !derivative && !deps.step.is_empty() {
        return fail(
            "only outputs and state derivatives have dependencies at communication points".into(),
        );
    }
    if !initial_unknown_of(v, states) && !deps.init.is_empty() {
        return fail("only initial unknowns have dependencies in Initialization Mode".into());
    }
    for name in Dependencies::names(deps.step) {
        match vars.iter().find(|d| d.name == name) {
            Some(d) if d.causality == Causality::Input => {}
            Some(d) if derivative && is_state(d, states) => {}
            Some(_) if derivative => {
                return fail(format!("dependency {name} is neither an input nor a state"))
            }
            Some(_) => return fail(format!("dependency {name} is not an input")),
            None => return fail(format!("dependency {name} is not a variable")),
        }
    }
    for name in Dependencies::names(deps.init) {
        match vars.iter().find(|d| d.name == name) {
            Some(d)
                if v.causality == Causality::CalculatedParameter
                    && d.causality != Causality::Parameter =>
            {
                return fail(format!(
                    "initialization dependency {name} of a calculated parameter is not a \
                     parameter"
                ));
            }
            Some(d) if initial_known(d) => {}
            Some(_) => {
                return fail(format!(
                    "initialization dependency {name} is neither an input nor a variable with \
                     initial = exact"
                ))
            }
            None => {
                return fail(format!(
                    "initialization dependency {name} is not a variable"
                ))
            }
        }
    }
    Ok(())
}

/// The 0-based indices in `vars` of `names`, ascending (declaration order), once each.
pub(crate) fn dependency_indices<M>(vars: &[Variable<M>], names: Names) -> Vec<usize> {
    let mut idx: Vec<usize> = Dependencies::names(names)
        .filter_map(|n| vars.iter().position(|v| v.name == n))
        .collect();
    idx.sort_unstable();
    idx.dedup();
    idx
}

/// `numbers` as an attribute value: space-separated, in the given order.
pub(crate) fn number_list(numbers: impl IntoIterator<Item = usize>) -> String {
    let v: Vec<String> = numbers.into_iter().map(|n| n.to_string()).collect();
    v.join(" ")
}

/// The attributes of the root element every FMI version shares: `fmiVersion`, `modelName`, the
/// model's identifying token (`token`: FMI 2.0's `guid`, FMI 3.0's `instantiationToken`, both
/// `M::GUID`), then the description and the provenance.
pub(crate) fn root_attributes<M: Model>(
    fmi_version: &'static str,
    token: &'static str,
) -> Vec<(&'static str, &'static str)> {
    let p = M::PROVENANCE;
    vec![
        ("fmiVersion", fmi_version),
        ("modelName", M::MODEL_IDENTIFIER),
        (token, M::GUID),
        ("description", M::DESCRIPTION),
        ("author", p.author),
        ("version", p.version),
        ("copyright", p.copyright),
        ("license", p.license),
        ("generationTool", p.generation_tool),
        ("variableNamingConvention", "structured"),
    ]
}

/// The units of `vars`, sorted, once each.
pub(crate) fn table_units<M>(vars: &[Variable<M>]) -> Vec<&'static str> {
    let mut unit_names: Vec<&'static str> = vars.iter().filter_map(|v| v.unit).collect();
    unit_names.sort_unstable();
    unit_names.dedup();
    unit_names
}

/// `<UnitDefinitions>` of `unit_names` with their base units (the same in FMI 2.0 and 3.0);
/// nothing when there are none.
pub(crate) fn unit_definitions(x: &mut Xml, unit_names: &[&str]) -> Result<(), XmlError> {
    if unit_names.is_empty() {
        return Ok(());
    }
    x.start("UnitDefinitions", &[])?;
    for &u in unit_names {
        let base = units::base_unit(u).map_err(XmlError)?;
        let exps: Vec<(&str, String)> = base
            .attributes()
            .into_iter()
            .map(|(k, e)| (k, e.to_string()))
            .collect();
        if exps.is_empty() {
            x.empty("Unit", &[("name", u)])?;
        } else {
            x.start("Unit", &[("name", u)])?;
            let attrs: Vec<(&str, &str)> = exps.iter().map(|(k, e)| (*k, e.as_str())).collect();
            x.empty("BaseUnit", &attrs)?;
            x.end("Unit")?;
        }
    }
    x.end("UnitDefinitions")
}

/// `<LogCategories>` ([`LOG_CATEGORIES`]), the descriptions' `fmi2` status names (`fmi2Error`)
/// written with `status_prefix` (`fmi3` gives `fmi3Error`).
pub(crate) fn log_categories(x: &mut Xml, status_prefix: &str) -> Result<(), XmlError> {
    x.start("LogCategories", &[])?;
    for (name, description, _) in LOG_CATEGORIES {
        let description = description.replace("fmi2", status_prefix);
        x.empty("Category", &[("name", name), ("description", &description)])?;
    }
    x.end("LogCategories")
}

/// `<DefaultExperiment>` ([`START_TIME`], [`STOP_TIME`], [`STEP_SIZE`]).
pub(crate) fn default_experiment(x: &mut Xml) -> Result<(), XmlError> {
    let (start, stop, step) = (
        START_TIME.to_string(),
        STOP_TIME.to_string(),
        STEP_SIZE.to_string(),
    );
    x.empty(
        "DefaultExperiment",
        &[
            ("startTime", &start),
            ("stopTime", &stop),
            ("stepSize", &step),
        ],
    )
}

/// The attributes of variable `v` every FMI version shares (`vr`: its value reference as text):
/// name, value reference, description (when not empty), causality, variability and `initial`.
pub(crate) fn variable_attributes<'a, M>(
    v: &'a Variable<M>,
    vr: &'a str,
) -> Vec<(&'static str, &'a str)> {
    let mut attrs: Vec<(&str, &str)> = vec![("name", v.name), ("valueReference", vr)];
    if !v.description.is_empty() {
        attrs.push(("description", v.description));
    }
    attrs.push(("causality", v.causality.name()));
    attrs.push(("variability", variability_attr(v.variability)));
    if let Some(initial) = initial_attr(v) {
        attrs.push(("initial", initial));
    }
    attrs
}

/// The type attributes of variable `v` (`start`: its [`start_value`]): unit and start.
pub(crate) fn type_attributes<'a, M>(
    v: &'a Variable<M>,
    start: &'a Option<String>,
) -> Vec<(&'static str, &'a str)> {
    let mut attrs: Vec<(&str, &str)> = Vec::new();
    if let Some(u) = v.unit {
        attrs.push(("unit", u));
    }
    if let Some(s) = start {
        attrs.push(("start", s));
    }
    attrs
}

/// One unknown of `<ModelStructure>`: its index in the table and the 0-based indices of what it
/// depends on ([`dependency_indices`]).
pub(crate) struct Unknown {
    pub(crate) index: usize,
    pub(crate) dependencies: Vec<usize>,
}

/// The unknowns of `<ModelStructure>`, each list in table order.
pub(crate) struct Structure {
    /// The outputs with their dependencies at communication points; an output that is a
    /// continuous state also depends on itself (a state is a known of Model Exchange).
    pub(crate) outputs: Vec<Unknown>,
    /// The state derivatives, in the order of the state vector, with the inputs and states
    /// they depend on (empty for a co-simulation-only model).
    pub(crate) derivatives: Vec<Unknown>,
    /// The initial unknowns ([`initial_unknown_of`]) with their dependencies in
    /// Initialization Mode.
    pub(crate) initial_unknowns: Vec<Unknown>,
}

/// The [`Structure`] of `M`'s table.
pub(crate) fn structure<M: Model>() -> Structure {
    let vars = M::variables();
    let states = M::CONTINUOUS_STATES;
    let unknown = |i: usize, names: Names| Unknown {
        index: i,
        dependencies: dependency_indices(vars, names),
    };
    let outputs = (0..vars.len())
        .filter(|&i| vars[i].causality == Causality::Output)
        .map(|i| {
            let mut u = unknown(i, vars[i].dependencies.step);
            if is_state(&vars[i], states) {
                u.dependencies.push(i);
                u.dependencies.sort_unstable();
                u.dependencies.dedup();
            }
            u
        })
        .collect();
    let derivatives = states
        .iter()
        .filter_map(|s| vars.iter().position(|v| v.name == s.derivative))
        .map(|i| unknown(i, vars[i].dependencies.step))
        .collect();
    let initial_unknowns = (0..vars.len())
        .filter(|&i| initial_unknown_of(&vars[i], states))
        .map(|i| unknown(i, vars[i].dependencies.init))
        .collect();
    Structure {
        outputs,
        derivatives,
        initial_unknowns,
    }
}

/// The `nominal` attribute of `v` if it is a continuous state whose nominal value
/// ([`Model::nominals`] on `M::default()`) is not 1, FMI's default.
pub(crate) fn nominal_attr<M: Model>(v: &Variable<M>, default: &M) -> Option<String> {
    let k = M::CONTINUOUS_STATES
        .iter()
        .position(|s| s.state == v.name)?;
    let mut nominals = vec![1.0; M::CONTINUOUS_STATES.len()];
    default.nominals(&mut nominals);
    (nominals[k] != 1.0).then(|| format!("{}", nominals[k]))
}

/// The 0-based index in `vars` of the state whose derivative is `v`, if it is one.
pub(crate) fn state_of<M>(
    vars: &[Variable<M>],
    v: &Variable<M>,
    states: &[ContinuousState],
) -> Option<usize> {
    let s = states.iter().find(|s| s.derivative == v.name)?;
    vars.iter().position(|o| o.name == s.state)
}

/// `modelDescription.xml` of model `M`.
pub fn model_description<M: Model>() -> Result<String, XmlError> {
    check_table::<M>()?;
    let vars = M::variables();
    let default = M::default();
    let mut x = Xml::new();
    x.decl()?;
    let mut root = root_attributes::<M>("2.0", "guid");
    root.push(("numberOfEventIndicators", "0"));
    x.start("fmiModelDescription", &root)?;
    if !M::CONTINUOUS_STATES.is_empty() {
        x.empty(
            "ModelExchange",
            &[
                ("modelIdentifier", M::MODEL_IDENTIFIER),
                ("needsExecutionTool", "false"),
                ("completedIntegratorStepNotNeeded", "true"),
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canNotUseMemoryManagementFunctions", "true"),
                ("canGetAndSetFMUstate", "true"),
                ("canSerializeFMUstate", "true"),
                ("providesDirectionalDerivative", "false"),
            ],
        )?;
    }
    x.empty(
        "CoSimulation",
        &[
            ("modelIdentifier", M::MODEL_IDENTIFIER),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ],
    )?;
    unit_definitions(&mut x, &table_units(vars))?;
    log_categories(&mut x, "fmi2")?;
    default_experiment(&mut x)?;

    x.start("ModelVariables", &[])?;
    for v in vars {
        let vr = v.vr.to_string();
        x.start("ScalarVariable", &variable_attributes(v, &vr))?;
        let start = start_value(v, &default);
        let mut attrs = type_attributes(v, &start);
        let state = state_of(vars, v, M::CONTINUOUS_STATES).map(|i| (i + 1).to_string());
        if let Some(state) = &state {
            attrs.push(("derivative", state));
        }
        let nominal = nominal_attr(v, &default);
        if let Some(nominal) = &nominal {
            attrs.push(("nominal", nominal));
        }
        x.empty(type_name(&v.access), &attrs)?;
        x.end("ScalarVariable")?;
    }
    x.end("ModelVariables")?;

    // <Derivatives> only for a Model Exchange model (a co-simulation FMU need not expose its
    // states, section 2.2.8). Indices and dependencies are 1-based.
    let Structure {
        outputs,
        derivatives,
        initial_unknowns,
    } = structure::<M>();
    x.start("ModelStructure", &[])?;
    for (list, container) in [
        (outputs, "Outputs"),
        (derivatives, "Derivatives"),
        (initial_unknowns, "InitialUnknowns"),
    ] {
        if list.is_empty() {
            continue;
        }
        x.start(container, &[])?;
        for u in list {
            let index = (u.index + 1).to_string();
            let deps = number_list(u.dependencies.iter().map(|i| i + 1));
            x.empty("Unknown", &[("index", &index), ("dependencies", &deps)])?;
        }
        x.end(container)?;
    }
    x.end("ModelStructure")?;
    x.end("fmiModelDescription")?;
    x.finish()
}
