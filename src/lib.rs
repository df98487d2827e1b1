//! CGNFTSMC quadrotor controller and plant as FMI 2.0 co-simulation FMUs.
//!
//! One shared library serves every model in [`MODELS`]; `fmi2Instantiate` dispatches on the GUID,
//! and `./build-fmu` packages the same binary under each model's identifier.

pub mod fmi;
pub mod models;

// The exported models: the single list. Add a model type implementing `fmi::model::Model` here,
// then run `cargo run --bin gen-xml` to (re)generate modelDescription/<id>.xml.
export_fmus!(models::Controller, models::Plant);
