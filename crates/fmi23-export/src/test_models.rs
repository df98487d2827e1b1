//! Test-only models (feature `test-models`), reachable through the C API in tests and never in
//! the shipped binary.
//!
//! * [`Integrator`]: `y' = k·u + c·z` with a chaotic logistic-map local `z`, so that FMU state
//!   restores are checked bit for bit; a validated tunable gain `k`; a fixed `mode`; switches
//!   that make `do_step` panic or an output non-finite.
//! * [`Echo`]: direct feedthrough of Real, Integer and Boolean inputs.

use serde::{Deserialize, Serialize};

use super::entry::ModelEntry;
use super::model::{
    Access, Causality, Dependencies, Model, ModelError, Names, Variability, Variable,
};

/// The test models, dispatched by GUID like the shipped ones.
pub static TEST_MODELS: &[ModelEntry] = &[ModelEntry::of::<Integrator>(), ModelEntry::of::<Echo>()];

/// A tiny integrator (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Integrator {
    pub u: f64,
    pub y: f64,
    pub k: f64,
    pub y0: f64,
    pub mode: i32,
    pub panic_in_step: bool,
    pub nan_output: bool,
    pub ky: f64,
    pub z: f64,
    pub steps: i32,
    pub two_k: f64,
}

impl Default for Integrator {
    fn default() -> Self {
        Integrator {
            u: 1.0,
            y: 0.0,
            k: 2.0,
            y0: 0.5,
            mode: 1,
            panic_in_step: false,
            nan_output: false,
            ky: 2.0,
            z: 0.3,
            steps: 0,
            two_k: 4.0,
        }
    }
}

impl Integrator {
    pub const VR_U: u32 = 0;
    pub const VR_Y: u32 = 1;
    pub const VR_K: u32 = 2;
    pub const VR_Y0: u32 = 3;
    pub const VR_MODE: u32 = 4;
    pub const VR_PANIC: u32 = 5;
    pub const VR_NAN: u32 = 6;
    pub const VR_KY: u32 = 7;
    pub const VR_STEPS: u32 = 8;
    pub const VR_TWO_K: u32 = 9;
    pub const VR_Z: u32 = 10;
}

#[allow(clippy::too_many_arguments)]
const fn var<M>(
    vr: u32,
    name: &'static str,
    causality: Causality,
    variability: Variability,
    unit: Option<&'static str>,
    description: &'static str,
    dependencies: Dependencies,
    access: Access<M>,
) -> Variable<M> {
    Variable {
        vr,
        name,
        causality,
        variability,
        unit,
        description,
        dependencies,
        access,
    }
}

use Causality as C;
use Variability as V;

/// No dependencies (inputs, parameters, locals).
const NONE: Dependencies = Dependencies::NONE;
/// `(step, init)` dependencies by name.
const fn d(step: Names, init: Names) -> Dependencies {
    Dependencies { step, init }
}

#[rustfmt::skip]
static INTEGRATOR_VARS: [Variable<Integrator>; 11] = [
    var(0, "u", C::Input, V::Continuous, Some("m/s"), "rate input", NONE,
        Access::Real { get: |m| m.u, set: Some(|m, v| m.u = v) }),
    var(1, "y", C::Output, V::Continuous, Some("m"), "integrated state", d(&[], &[&["y0"]]),
        Access::Real { get: |m| m.y, set: None }),
    var(2, "k", C::Parameter, V::Tunable, Some("1"), "gain, must be > 0", NONE,
        Access::Real { get: |m| m.k, set: Some(|m, v| m.k = v) }),
    var(3, "y0", C::Parameter, V::Fixed, Some("m"), "initial state", NONE,
        Access::Real { get: |m| m.y0, set: Some(|m, v| m.y0 = v) }),
    var(4, "mode", C::Parameter, V::Fixed, None, "1 or 2", NONE,
        Access::Integer { get: |m| m.mode, set: Some(|m, v| m.mode = v) }),
    var(5, "test.panic_in_step", C::Parameter, V::Tunable, None, "", NONE,
        Access::Boolean { get: |m| m.panic_in_step, set: Some(|m, v| m.panic_in_step = v) }),
    var(6, "test.nan_output", C::Parameter, V::Tunable, None, "", NONE,
        Access::Boolean { get: |m| m.nan_output, set: Some(|m, v| m.nan_output = v) }),
    var(7, "ky", C::Output, V::Continuous, Some("m/s"), "k*u (feedthrough)", d(&[&["u"]], &[&["u", "k", "test.nan_output"]]),
        Access::Real { get: |m| m.ky, set: None }),
    var(8, "steps", C::Output, V::Discrete, None, "number of steps taken", NONE,
        Access::Integer { get: |m| m.steps, set: None }),
    var(9, "two_k", C::CalculatedParameter, V::Tunable, Some("1"), "2k", d(&[], &[&["k"]]),
        Access::Real { get: |m| m.two_k, set: None }),
    var(10, "z", C::Local, V::Continuous, None, "logistic map", NONE,
        Access::Real { get: |m| m.z, set: None }),
];

impl Model for Integrator {
    const PROVENANCE: crate::model::Provenance = crate::provenance!();
    const MODEL_IDENTIFIER: &'static str = "TestIntegrator";
    const GUID: &'static str = "{5a1f0e2c-0000-4000-8000-000000000001}";
    const DESCRIPTION: &'static str = "Test integrator (glue tests only)";

    fn variables() -> &'static [Variable<Self>] {
        &INTEGRATOR_VARS
    }

    fn apply_parameters(&mut self) -> Result<(), ModelError> {
        if !(self.k > 0.0 && self.k.is_finite()) {
            return Err(ModelError {
                variable: Some("k"),
                message: "must be > 0 and finite".into(),
            });
        }
        if !(self.mode == 1 || self.mode == 2) {
            return Err(ModelError {
                variable: Some("mode"),
                message: "must be 1 or 2".into(),
            });
        }
        self.two_k = 2.0 * self.k;
        if self.steps == 0 {
            self.y = self.y0;
        }
        Ok(())
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        self.ky = if self.nan_output {
            f64::NAN
        } else {
            self.k * self.u
        };
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        if self.panic_in_step {
            panic!("test panic requested");
        }
        self.z = 3.9 * self.z * (1.0 - self.z);
        let c = if self.mode == 2 { 0.1 } else { 0.01 };
        self.y += h * (self.k * self.u + c * self.z);
        self.steps += 1;
        Ok(())
    }
}

/// Direct feedthrough of each input type.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Echo {
    pub a: f64,
    pub n: i32,
    pub flag: bool,
    pub a_out: f64,
    pub n_out: i32,
    pub flag_out: bool,
}

#[rustfmt::skip]
static ECHO_VARS: [Variable<Echo>; 6] = [
    var(0, "a", C::Input, V::Continuous, Some("N.m"), "Real input", NONE,
        Access::Real { get: |m| m.a, set: Some(|m, v| m.a = v) }),
    var(1, "n", C::Input, V::Discrete, None, "Integer input", NONE,
        Access::Integer { get: |m| m.n, set: Some(|m, v| m.n = v) }),
    var(2, "flag", C::Input, V::Discrete, None, "Boolean input", NONE,
        Access::Boolean { get: |m| m.flag, set: Some(|m, v| m.flag = v) }),
    var(3, "a_out", C::Output, V::Continuous, Some("N.m"), "a", d(&[&["a"]], &[&["a"]]),
        Access::Real { get: |m| m.a_out, set: None }),
    var(4, "n_out", C::Output, V::Discrete, None, "n", d(&[&["n"]], &[&["n"]]),
        Access::Integer { get: |m| m.n_out, set: None }),
    var(5, "flag_out", C::Output, V::Discrete, None, "flag", d(&[&["flag"]], &[&["flag"]]),
        Access::Boolean { get: |m| m.flag_out, set: None }),
];

impl Model for Echo {
    const PROVENANCE: crate::model::Provenance = crate::provenance!();
    const MODEL_IDENTIFIER: &'static str = "TestEcho";
    const GUID: &'static str = "{5a1f0e2c-0000-4000-8000-000000000002}";
    const DESCRIPTION: &'static str = "Test feedthrough (glue tests only)";

    fn variables() -> &'static [Variable<Self>] {
        &ECHO_VARS
    }

    fn apply_parameters(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        self.a_out = self.a;
        self.n_out = self.n;
        self.flag_out = self.flag;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), ModelError> {
        Ok(())
    }
}
