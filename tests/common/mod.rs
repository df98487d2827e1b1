//! Shared helpers: instances of the test models driven through the exported C functions, with a
//! recording C logger.
#![allow(dead_code)]

pub use quadrotor_fmu::c_api::*;
pub use quadrotor_fmu::fmi::model::Model;
#[allow(unused_imports)]
pub use quadrotor_fmu::fmi::test_models::{Echo, Integrator};
pub use quadrotor_fmu::fmi::testing::{Record, TestLogger};
pub use quadrotor_fmu::fmi::types::*;

fmi23_export::fmu_test_harness!();

// The loop's variable names (POSE_AND_RATES, ...), shared with the benchmarks.
#[path = "../../bench/criterion/support/names.rs"]
mod names;
#[allow(unused_imports)]
pub use names::*;
