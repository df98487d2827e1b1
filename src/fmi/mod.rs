//! Generic FMI 2.0 co-simulation export glue for any [`model::Model`]: C types, state machine,
//! logging, FMU state (de)serialization, `modelDescription.xml` and documentation generation,
//! FMU packaging, and the exported C API.

#[cfg(feature = "tools")]
pub mod doc;
pub mod exports;
pub(crate) mod instance;
pub mod log;
pub mod model;
#[cfg(feature = "tools")]
pub mod package;
pub mod registry;
pub mod serial;
pub mod state;
#[cfg(feature = "test-models")]
pub mod test_models;
#[cfg(feature = "test-models")]
pub mod testing;
pub mod types;
#[cfg(feature = "tools")]
pub mod units;
#[cfg(feature = "tools")]
pub mod xml;

pub use registry::ModelEntry;
