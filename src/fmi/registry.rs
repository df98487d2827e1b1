//! The registry of exported models: one cdylib serves every model in it, dispatching on the GUID
//! passed to `fmi2Instantiate`. The list itself is the [`export_fmus!`](crate::export_fmus)
//! invocation in `src/lib.rs`.

use super::instance::{ModelSlave, Slave};
use super::model::Model;
#[cfg(feature = "tools")]
use super::{doc, xml};

/// Everything the glue, the XML generator and the packager need to know about one model.
pub struct ModelEntry {
    pub model_identifier: &'static str,
    pub guid: &'static str,
    pub description: &'static str,
    pub(crate) new_slave: fn() -> Box<dyn Slave>,
    /// Generates `modelDescription.xml`.
    #[cfg(feature = "tools")]
    pub model_description: fn() -> Result<String, xml::XmlError>,
    /// Generates `documentation/index.html`.
    #[cfg(feature = "tools")]
    pub documentation: fn() -> Result<String, xml::XmlError>,
    /// Generates this model's section of `docs/interface.md`.
    #[cfg(feature = "tools")]
    pub markdown: fn() -> Result<String, xml::XmlError>,
}

impl ModelEntry {
    /// The entry for model `M`.
    pub const fn of<M: Model>() -> ModelEntry {
        ModelEntry {
            model_identifier: M::MODEL_IDENTIFIER,
            guid: M::GUID,
            description: M::DESCRIPTION,
            new_slave: ModelSlave::<M>::boxed,
            #[cfg(feature = "tools")]
            model_description: xml::model_description::<M>,
            #[cfg(feature = "tools")]
            documentation: doc::documentation::<M>,
            #[cfg(feature = "tools")]
            markdown: doc::markdown::<M>,
        }
    }
}

/// Declare the models this library exports as FMUs, in one list:
/// `export_fmus!(crate::models::Controller, crate::models::Plant);`
/// defines `pub static MODELS: &[ModelEntry]`.
#[macro_export]
macro_rules! export_fmus {
    ($($model:ty),* $(,)?) => {
        /// The models this library exports (packaged as FMUs by `./build-fmu`).
        pub static MODELS: &[$crate::fmi::ModelEntry] =
            &[$($crate::fmi::ModelEntry::of::<$model>()),*];
    };
}

/// Every model `fmi2Instantiate` can create: the shipped ones and, with the `test-models`
/// feature, the test models, with `bench-models` the benchmark floor (`Passthrough`).
pub fn all_models() -> impl Iterator<Item = &'static ModelEntry> {
    crate::MODELS
        .iter()
        .chain(test_models().iter())
        .chain(bench_models().iter())
}

#[cfg(feature = "bench-models")]
fn bench_models() -> &'static [ModelEntry] {
    crate::models::passthrough::BENCH_MODELS
}

#[cfg(not(feature = "bench-models"))]
fn bench_models() -> &'static [ModelEntry] {
    &[]
}

#[cfg(feature = "test-models")]
fn test_models() -> &'static [ModelEntry] {
    super::test_models::TEST_MODELS
}

#[cfg(not(feature = "test-models"))]
fn test_models() -> &'static [ModelEntry] {
    &[]
}

/// The model with this GUID.
pub fn find_by_guid(guid: &[u8]) -> Option<&'static ModelEntry> {
    all_models().find(|e| e.guid.as_bytes() == guid)
}
