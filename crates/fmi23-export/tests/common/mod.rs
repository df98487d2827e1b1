//! Shared helpers: instances of the test models driven through the exported C functions, with a
//! recording C logger.
#![allow(dead_code)]

// The C API over no model of its own: with feature `test-models` (on for tests) fmi2Instantiate
// creates the test models.
fmi23_export::export_fmus!();
pub use self::c_api::*;
pub use fmi23_export::model::Model;
#[allow(unused_imports)]
pub use fmi23_export::test_models::{Echo, Integrator};
pub use fmi23_export::testing::{Record, TestLogger};
pub use fmi23_export::types::*;

fmi23_export::fmu_test_harness!();
