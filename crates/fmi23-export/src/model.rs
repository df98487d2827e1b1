//! The contract between the glue (FMI 2.0 and 3.0) and a model.
//!
//! A model is a plain Rust value holding *all* of its state (so `fmi2GetFMUstate` is a clone and
//! serialization is serde). It declares every FMI variable exactly once, in the table returned by
//! [`Model::variables`]: value reference, name, causality, variability, unit, description and the
//! getter/setter. The start value of a variable is what its getter returns on `M::default()`, so
//! it is not written twice. `modelDescription.xml` is generated from this table.

use serde::{de::DeserializeOwned, Serialize};

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

impl Causality {
    /// The `causality` attribute value of modelDescription.xml (also used in messages).
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// Names of variables of the same model, as a union of groups: a group (say, the gains one law
/// reads) is written once and shared by every unknown that depends on it. Duplicates are fine.
pub type Names = &'static [&'static [&'static str]];

/// What an unknown depends on (ModelStructure `dependencies`, FMI 2.0 section 2.2.8), by name.
/// Declared with the variable, in the table; the XML lists the indices, sorted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Dependencies {
    /// `<Outputs>`: the inputs an output depends on at a communication point (direct
    /// feedthrough). Empty for a variable that is not an output.
    pub step: Names,
    /// `<InitialUnknowns>`: the knowns an output or calculated parameter depends on in
    /// Initialization Mode (inputs and variables with `initial = "exact"`: parameters). Empty
    /// for a variable that is not an initial unknown.
    pub init: Names,
}

impl Dependencies {
    /// Depends on nothing (inputs, parameters; constant unknowns).
    pub const NONE: Dependencies = Dependencies {
        step: &[],
        init: &[],
    };

    /// Every name in `names`, once, in declaration order of the groups.
    pub fn names(names: Names) -> impl Iterator<Item = &'static str> {
        names.iter().flat_map(|g| g.iter().copied())
    }
}

/// Typed access to the variable's value inside the model.
pub enum Access<M: 'static> {
    Real {
        get: fn(&M) -> f64,
        set: Option<fn(&mut M, f64)>,
    },
    Integer {
        get: fn(&M) -> i32,
        set: Option<fn(&mut M, i32)>,
    },
    Boolean {
        get: fn(&M) -> bool,
        set: Option<fn(&mut M, bool)>,
    },
}

/// One FMI variable, declared once.
pub struct Variable<M: 'static> {
    /// Value reference. In the table, `variables()[i].vr == i`, so lookup is an index.
    pub vr: u32,
    pub name: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// SI unit name (declared in UnitDefinitions), if any.
    pub unit: Option<&'static str>,
    pub description: &'static str,
    /// ModelStructure dependencies: for outputs and calculated parameters, else
    /// [`Dependencies::NONE`].
    pub dependencies: Dependencies,
    pub access: Access<M>,
}

/// An error a model reports; the glue logs it and maps it to a status.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    /// The offending variable's name, when there is one.
    pub variable: Option<&'static str>,
    /// Human-readable reason (the rule that was broken).
    pub message: String,
}

impl core::fmt::Display for ModelError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.variable {
            Some(v) => write!(f, "{v}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

/// A section of a model's `documentation/index.html`: a heading and its body, an XHTML fragment
/// (one or more elements, well-formed: the generator refuses it otherwise).
pub struct DocSection {
    /// The section's `id` (anchor).
    pub id: &'static str,
    pub title: &'static str,
    pub body: &'static str,
}

/// The hand-written parts of a model's `documentation/index.html`. Everything else on the page
/// (the parameter tables, the variable table) is generated from the variable table. Used only
/// by the documentation generator, so none of it is linked into an FMU binary.
pub struct Documentation {
    /// Sections shown after the model's description, in this order.
    pub sections: &'static [DocSection],
    /// Parameter groups, `(name prefix, title)`: a parameter goes to the first group whose
    /// prefix starts its name (`("x.", "Channel x")`), else to `other_parameters`.
    pub parameter_groups: &'static [(&'static str, &'static str)],
    /// Title of the group of parameters no prefix matches (listed first).
    pub other_parameters: &'static str,
}

impl Documentation {
    /// No hand-written sections, one parameter group.
    pub const NONE: Documentation = Documentation {
        sections: &[],
        parameter_groups: &[],
        other_parameters: "Parameters",
    };
}

/// Who made the model: the `author`, `version`, `copyright`, `license` and `generationTool`
/// attributes of `modelDescription.xml`. [`provenance!`](crate::provenance) fills it from the
/// calling crate's `Cargo.toml`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Provenance {
    pub author: &'static str,
    pub version: &'static str,
    /// The whole `copyright` attribute (`provenance!` writes `Copyright (c) <authors>`).
    pub copyright: &'static str,
    pub license: &'static str,
    pub generation_tool: &'static str,
}

/// The [`Provenance`] of the crate that invokes it, from its `CARGO_PKG_*` variables:
/// `const PROVENANCE: Provenance = fmi23_export::provenance!();` makes `generationTool`
/// `"<package name> <version>"`.
#[macro_export]
macro_rules! provenance {
    () => {
        $crate::model::Provenance {
            author: env!("CARGO_PKG_AUTHORS"),
            version: env!("CARGO_PKG_VERSION"),
            copyright: concat!("Copyright (c) ", env!("CARGO_PKG_AUTHORS")),
            license: env!("CARGO_PKG_LICENSE"),
            generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")),
        }
    };
}

/// A co-simulation model the glue can export.
pub trait Model: Default + Clone + Serialize + DeserializeOwned + 'static {
    /// modelIdentifier (= FMU file stem, = shared library name).
    const MODEL_IDENTIFIER: &'static str;
    /// Fixed GUID literal, checked at `fmi2Instantiate`.
    const GUID: &'static str;
    /// One-line model description for the XML.
    const DESCRIPTION: &'static str;
    /// The hand-written parts of `documentation/index.html`.
    const DOCUMENTATION: Documentation = Documentation::NONE;
    /// Author, version, copyright, license and generation tool for the XML; usually
    /// `fmi23_export::provenance!()`.
    const PROVENANCE: Provenance;

    /// The variable table; `variables()[i].vr == i`.
    fn variables() -> &'static [Variable<Self>];

    /// Validate every parameter and rebuild derived quantities. Called at
    /// `fmi2ExitInitializationMode` (error → `fmi2Error`), after a tunable parameter is set
    /// while stepping (error → the glue puts the model back as it was before the call and
    /// returns `fmi2Discard`) and on a copy of a restored FMU state. Setters only store values:
    /// derived quantities change here alone. Every variable an error names is in the table.
    fn apply_parameters(&mut self) -> Result<(), ModelError>;

    /// Recompute outputs from the current inputs, parameters and state (direct feedthrough).
    /// The glue keeps the one staleness flag: it calls this before a `fmi2Get*` and before a
    /// `fmi2DoStep` when an input or parameter was set (or a state restored) since the outputs
    /// were last computed, so a model never tracks staleness itself. An input counts only if
    /// some output or calculated parameter declares it among its [`Dependencies`] (or the
    /// model has a local variable): setting an input nothing depends on does not make the
    /// outputs stale, so what is computed here must not depend on undeclared inputs.
    fn update_outputs(&mut self) -> Result<(), ModelError>;

    /// Advance the model from `t` to `t + h`. Called with the outputs up to date with the
    /// inputs (see [`Model::update_outputs`]); the outputs read after it, until an input or a
    /// parameter is set, are those it leaves: a model whose outputs follow its state or time
    /// updates them here, one that holds its command (a zero-order hold) leaves them.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError>;

    /// `fmi2SetupExperiment`'s `startTime` (the first communication point), for models whose
    /// outputs are functions of time. `fmi2Reset` starts again from `M::default()` at t = 0.
    fn setup_experiment(&mut self, _start_time: f64) {}

    /// Model Exchange: the continuous states `x` of `ẋ = f(x, u, p)`, in the order of the
    /// state vector, each named by its variable in the table and by the variable of its
    /// derivative (a local declared with [`Table::derivative`](crate::table::Table::derivative)).
    /// Empty (the default): the model is co-simulation only, and `fmi2Instantiate` refuses
    /// `fmi2ModelExchange`. A model that declares states also implements the four methods below;
    /// the glue checks every length, so each sees slices of exactly `CONTINUOUS_STATES.len()`.
    const CONTINUOUS_STATES: &'static [ContinuousState] = &[];

    /// Copy the continuous states into `x` (`fmi2GetContinuousStates`).
    fn continuous_states(&self, _x: &mut [f64]) {}

    /// Set the continuous states from `x` (`fmi2SetContinuousStates`; every value finite: the
    /// glue refuses the call otherwise). The outputs are recomputed before they are next read.
    fn set_continuous_states(&mut self, _x: &[f64]) {}

    /// The derivatives `ẋ = f(x, u, p)` at the current states, inputs and parameters into `dx`
    /// (`fmi2GetDerivatives`). No hidden integrator: nothing in the model changes.
    fn derivatives(&self, _dx: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    /// The nominal magnitude of each state (`fmi2GetNominalsOfContinuousStates`), for the
    /// integrator's error weights; they never change, so `fmi2NewDiscreteStates` reports
    /// `nominalsOfContinuousStatesChanged = false`. Default 1.
    fn nominals(&self, nominal: &mut [f64]) {
        nominal.fill(1.0);
    }
}

/// One continuous state of a Model Exchange model: the variable holding it and the variable
/// holding its derivative, by name (both in the table; the XML writes the derivative's
/// `derivative` attribute and `<Derivatives>` from these pairs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContinuousState {
    pub state: &'static str,
    pub derivative: &'static str,
}

/// A fingerprint of `M`'s variable table: CRC-32 of the model identifier and, per variable, its
/// value reference, name, type, causality, variability and unit. A serialized FMU state carries
/// it, so a state written by a build with another variable table is refused.
pub fn schema_hash<M: Model>() -> u32 {
    let mut h = crc32fast::Hasher::new();
    h.update(M::MODEL_IDENTIFIER.as_bytes());
    for v in M::variables() {
        let kind: u8 = match v.access {
            Access::Real { .. } => b'R',
            Access::Integer { .. } => b'I',
            Access::Boolean { .. } => b'B',
        };
        h.update(&v.vr.to_le_bytes());
        h.update(v.name.as_bytes());
        h.update(&[0, kind, v.causality as u8, v.variability as u8]);
        h.update(v.unit.unwrap_or("").as_bytes());
        h.update(&[0]);
    }
    h.finalize()
}
