//! # quadcore — the paper's control laws and quadrotor model, with no FMI in them
//!
//! Per channel a tracking differentiator ([`td`]), a linear extended state observer ([`eso`]) and
//! the corrected non-singular fast terminal sliding-mode law ([`tsm`]); the four-channel
//! controller with its baselines ([`controller`]); the Newton–Euler plant ([`plant`]) with the
//! corrected X mixer ([`mixer`]); the paper's benchmark scenario ([`scenario`]); the measured
//! pose ([`sensor`]: seeded Gaussian noise from our own generator and sampler, [`noise`], the
//! same bits on every platform); and, with the `std` feature, a pure-Rust closed-loop runner
//! ([`sim`]).
//!
//! Conventions (design §1, docs/design.md): z up, ZYX Euler angles, errors `e = reference − measurement`,
//! `sign(0) = 0`, SI units. The crate is `no_std` so that the code that runs in the FMU can fly on
//! a flight board (`make embedded` builds it for `thumbv7em-none-eabihf`).
#![cfg_attr(not(any(feature = "std", test)), no_std)]
#![forbid(unsafe_code)]

pub mod controller;
pub mod error;
pub mod eso;
pub mod math;
pub mod mixer;
pub mod noise;
pub mod pid;
pub mod plant;
pub mod power;
pub mod scenario;
pub mod sensor;
#[cfg(feature = "std")]
pub mod sim;
pub mod td;
pub mod tsm;

pub use controller::{Channel, Controller, ControllerKind, ControllerParams, Measurement, Output};
pub use error::{ParamError, Rule};
pub use plant::{InputMode, Plant, PlantParams};
