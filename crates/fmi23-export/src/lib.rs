//! Export any Rust model as an FMI 2.0 and FMI 3.0 FMU: co-simulation, and Model Exchange for a
//! model that declares continuous states.
//!
//! A model is a type implementing [`model::Model`]: its variables, declared once in a table
//! ([`table::Table`]) with their causality, variability, unit, description, dependencies and
//! accessors; three hooks (`apply_parameters`, `update_outputs`, `do_step`); serde for the FMU
//! state; for Model Exchange, its continuous states (`Model::CONTINUOUS_STATES`) and their
//! derivatives. From that the crate provides
//! - the FMI 2.0 and FMI 3.0 C APIs ([`export_fmus!`] in the crate built as the `cdylib`): every
//!   entry point checks the instance pointer and the state machine of the standard, catches
//!   panics and logs through the master's logger ([`exports`], [`exports3`], [`state`], [`log`]);
//! - FMU state get/set/serialize ([`serial`]);
//! - with feature `tools`: `modelDescription.xml` with an exact `<ModelStructure>` ([`xml`];
//!   the FMI 3.0 one from the same table, [`xml3`]),
//!   `documentation/index.html` and a Markdown interface table ([`doc`]), and the `.fmu`
//!   archive ([`package`]).
//!
//! Nothing here knows any particular model; with feature `test-models` two small models
//! ([`test_models`]) are reachable through the C API for tests and fuzzers.
//!
//! # A minimal model, end to end
//!
//! A variable table, then `modelDescription.xml`, then the `.fmu` (this is
//! `examples/minimal.rs`; `cargo run -p fmi23-export --example minimal --features tools -- DIR`
//! also builds the shared library into the archive).
//!
//! ```
//! use std::sync::OnceLock;
//! use fmi23_export::model::{Dependencies, Model, ModelError, Variability, Variable};
//! use fmi23_export::table::{Table, Variables};
//!
//! /// y = k·u, and x integrates y.
//! #[derive(Clone, Default, serde::Serialize, serde::Deserialize)]
//! struct Gain { u: f64, k: f64, y: f64, x: f64 }
//!
//! fn table() -> Variables<Gain> {
//!     let mut t = Table::<Gain>::default();
//!     t.input("u", "1", "input", |m| m.u, |m, v| m.u = v);
//!     fmi23_export::real!(t, "k", Variability::Tunable, None, "gain"; k);
//!     t.output("y", None, "k·u", Dependencies { step: &[&["u"]], init: &[&["u", "k"]] }, |m| m.y);
//!     t.output("x", None, "∫y dt", Dependencies::NONE, |m| m.x);
//!     t.finish()
//! }
//!
//! impl Model for Gain {
//!     const MODEL_IDENTIFIER: &'static str = "Gain";
//!     const GUID: &'static str = "{5b1e3c1a-0000-4000-8000-000000000001}";
//!     const DESCRIPTION: &'static str = "y = k u";
//!     const PROVENANCE: fmi23_export::model::Provenance = fmi23_export::provenance!();
//!     fn variables() -> &'static [Variable<Self>] {
//!         static T: OnceLock<Variables<Gain>> = OnceLock::new();
//!         T.get_or_init(table).as_slice()
//!     }
//!     fn apply_parameters(&mut self) -> Result<(), ModelError> { Ok(()) }
//!     fn update_outputs(&mut self) -> Result<(), ModelError> {
//!         self.y = self.k * self.u;
//!         Ok(())
//!     }
//!     fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
//!         self.x += h * self.k * self.u;
//!         self.update_outputs()
//!     }
//! }
//!
//! // In the cdylib crate this one line also defines the exported fmi2* symbols.
//! fmi23_export::export_fmus!(Gain);
//!
//! fn main() -> Result<(), Box<dyn std::error::Error>> {
//!     // modelDescription.xml (feature `tools`), then the .fmu around the built library.
//!     let xml = (MODELS[0].model_description)()?;
//!     assert!(xml.contains(r#"<ScalarVariable name="y" valueReference="2""#));
//!     let so = b"(the bytes of the built libgain.so)";
//!     let fmu = fmi23_export::package::fmu_archive(&MODELS[0], so, None)?;
//!     assert!(fmu.starts_with(b"PK"));
//!     Ok(())
//! }
//! ```
#![deny(unsafe_op_in_unsafe_fn)]

#[cfg(feature = "tools")]
pub mod doc;
pub mod entry;
pub mod exports;
pub mod exports3;
pub(crate) mod instance;
pub mod log;
pub mod model;
#[cfg(feature = "tools")]
pub mod package;
pub mod registry;
pub mod serial;
pub mod state;
#[macro_use]
pub mod table;
#[cfg(feature = "test-models")]
pub mod test_models;
#[cfg(feature = "test-models")]
pub mod testing;
pub mod types;
pub mod types3;
#[cfg(feature = "tools")]
pub mod units;
#[cfg(feature = "tools")]
pub mod xml;
pub mod xml3;

pub use entry::ModelEntry;
