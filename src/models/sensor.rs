//! `QuadrotorSensor`: the measured pose, as an FMI 2.0 co-simulation model between the plant
//! and the controller. Inputs: the true pose and rates (the plant's outputs, same names);
//! outputs `measured.<axis>` = true + bias + seeded Gaussian noise
//! ([`quadcore::sensor::Sensor`], one sample per communication step), which the controller
//! reads as its pose and rate inputs.
//!
//! Direct feedthrough, sampled: the outputs are the inputs as last set plus the current
//! sample's error. `fmi2DoStep(t_k, h)` ends sample k and draws sample k + 1, but leaves the
//! outputs as they are (a zero-order hold, like the controller's command), so a master that
//! reads them after the step (fmucontainer's sequential mode) and one that reads them after
//! setting the inputs (the fmpy loop) see the same measurement of y_k. The stream restarts from
//! `seed` at initialisation, at `fmi2Reset` and on re-instantiation; the FMU state carries it.

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use super::model_error;
use crate::fmi::model::{Dependencies, Documentation, Model, ModelError, Variability, Variable};
use fmi23_export::table::{Table, Variables};
use fmi23_export::{input, integer, real};

/// The sensor model.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Sensor {
    core: quadcore::sensor::Sensor,
    /// `seed` as set: its 32 bits are the stream's seed (`core.params.seed`).
    seed: i32,
    /// Inputs: the true `[x, y, z, φ, θ, ψ, ẋ, ẏ, ż, φ̇, θ̇, ψ̇]`.
    truth: [f64; 12],
    /// Outputs: their measurement in the current sample, as last computed.
    measured: [f64; 12],
    /// False until the first step: until then (re)applying parameters restarts the stream from
    /// `seed`, so the run starts at sample 0 of the seed as finally set.
    started: bool,
}

/// Applies `$m!(t, index, name, unit, what)` to the twelve axes, in stream order
/// ([`quadcore::sensor::AXES`]).
#[rustfmt::skip]
macro_rules! for_each_axis {
    ($m:ident, $t:ident) => {
        $m!($t, 0, "x", "m", "position x");
        $m!($t, 1, "y", "m", "position y");
        $m!($t, 2, "z", "m", "position z (up)");
        $m!($t, 3, "phi", "rad", "roll phi (ZYX Euler angle)");
        $m!($t, 4, "theta", "rad", "pitch theta (ZYX Euler angle)");
        $m!($t, 5, "psi", "rad", "yaw psi (ZYX Euler angle, not wrapped)");
        $m!($t, 6, "vx", "m/s", "velocity dx/dt (world frame)");
        $m!($t, 7, "vy", "m/s", "velocity dy/dt (world frame)");
        $m!($t, 8, "vz", "m/s", "velocity dz/dt (world frame, up)");
        $m!($t, 9, "phi_dot", "rad/s", "Euler-angle rate dphi/dt (not the body rate p)");
        $m!($t, 10, "theta_dot", "rad/s", "Euler-angle rate dtheta/dt (not the body rate q)");
        $m!($t, 11, "psi_dot", "rad/s", "Euler-angle rate dpsi/dt (not the body rate r)");
    };
}

macro_rules! true_input {
    ($t:ident, $i:literal, $name:literal, $unit:literal, $what:literal) => {
        input!($t, $name, $unit, concat!("true ", $what, " (the plant's output)"); truth[$i]);
    };
}

macro_rules! measured_output {
    ($t:ident, $i:literal, $name:literal, $unit:literal, $what:literal) => {
        $t.output(
            concat!("measured.", $name),
            Some($unit),
            concat!(
                "measured ",
                $what,
                ": ",
                $name,
                " + bias.",
                $name,
                " + sigma.",
                $name,
                " times this step's standard normal deviate (exactly ",
                $name,
                " when that error is 0)"
            ),
            Dependencies {
                step: &[&[$name]],
                init: &[&[
                    $name,
                    concat!("sigma.", $name),
                    concat!("bias.", $name),
                    "seed",
                ]],
            },
            |m| m.measured[$i],
        );
    };
}

macro_rules! sigma_parameter {
    ($t:ident, $i:literal, $name:literal, $unit:literal, $what:literal) => {
        real!($t, concat!("sigma.", $name), Variability::Tunable, Some($unit),
            concat!("standard deviation of the Gaussian noise on the ", $what, ", in [0, 1e6] (0: none)");
            core.params.sigma[$i]);
    };
}

macro_rules! bias_parameter {
    ($t:ident, $i:literal, $name:literal, $unit:literal, $what:literal) => {
        real!($t, concat!("bias.", $name), Variability::Tunable, Some($unit),
            concat!("constant error added to the ", $what, ", in [-1e6, 1e6]");
            core.params.bias[$i]);
    };
}

fn table() -> Variables<Sensor> {
    let mut t = Table::<Sensor>::default();
    for_each_axis!(true_input, t);
    for_each_axis!(measured_output, t);
    for_each_axis!(sigma_parameter, t);
    for_each_axis!(bias_parameter, t);
    integer!(t, "seed", Variability::Fixed,
        "seed of the noise stream (its 32 bits; xoshiro256** seeded by SplitMix64, polar-method normals: the same numbers on every platform)";
        seed);
    t.finish()
}

impl Model for Sensor {
    const PROVENANCE: fmi23_export::model::Provenance = fmi23_export::provenance!();
    const MODEL_IDENTIFIER: &'static str = "QuadrotorSensor";
    const GUID: &'static str = "{6e0c2a94-51d7-4b8e-93f2-7a1d4c5b8e06}";
    const DESCRIPTION: &'static str = "Quadrotor pose sensor: the true pose and rates plus a \
        constant bias and seeded Gaussian noise per axis, one sample per communication step";
    const DOCUMENTATION: Documentation = super::doc::SENSOR;

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Variables<Sensor>> = OnceLock::new();
        TABLE.get_or_init(table).as_slice()
    }

    fn apply_parameters(&mut self) -> Result<(), ModelError> {
        self.core.params.seed = u64::from(self.seed as u32);
        self.core.params.validate().map_err(model_error)?;
        if !self.started {
            self.core.restart();
        }
        Ok(())
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        let measured = self.core.measure(&self.truth);
        if let Some(i) = measured.iter().position(|v| !v.is_finite()) {
            return Err(ModelError {
                variable: None,
                message: format!(
                    "the measurement of {} is not finite (true value {})",
                    quadcore::sensor::AXES[i],
                    self.truth[i]
                ),
            });
        }
        self.measured = measured;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), ModelError> {
        // Zero-order hold: the outputs keep this sample's measurement until an input or a
        // parameter is set; the next one uses the next sample's error.
        self.core.advance();
        self.started = true;
        Ok(())
    }
}
