//! A minimal FMU: `y = k·u`, and `x` integrates `y`. Built as a `cdylib`
//! (`cargo build -p fmi23-export --example minimal` → `target/debug/examples/libminimal.so`),
//! this file is the whole FMU binary; `examples/minimal_fmu.rs` packages it as `Gain.fmu`.

use std::sync::OnceLock;

use fmi23_export::model::{Dependencies, Model, ModelError, Provenance, Variability, Variable};
use fmi23_export::table::{Table, Variables};

#[derive(Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Gain {
    u: f64,
    k: f64,
    y: f64,
    x: f64,
}

fn table() -> Variables<Gain> {
    let mut t = Table::<Gain>::default();
    t.input("u", "1", "Input", |m| m.u, |m, v| m.u = v);
    fmi23_export::real!(t, "k", Variability::Tunable, None, "Gain"; k);
    t.output(
        "y",
        None,
        "k·u",
        Dependencies {
            step: &[&["u"]],
            init: &[&["u", "k"]],
        },
        |m| m.y,
    );
    t.output("x", None, "Integral of y", Dependencies::NONE, |m| m.x);
    t.finish()
}

impl Model for Gain {
    const MODEL_IDENTIFIER: &'static str = "Gain";
    const GUID: &'static str = "{5b1e3c1a-6f2d-4c1e-9a57-0d0c0ffee001}";
    const DESCRIPTION: &'static str = "y = k u, x = integral of y (fmi23-export example)";
    const PROVENANCE: Provenance = fmi23_export::provenance!();

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Variables<Gain>> = OnceLock::new();
        TABLE.get_or_init(table).as_slice()
    }

    fn apply_parameters(&mut self) -> Result<(), ModelError> {
        if self.k.is_finite() {
            Ok(())
        } else {
            Err(ModelError {
                variable: Some("k"),
                message: "k must be finite".into(),
            })
        }
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        self.y = self.k * self.u;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        // The glue has called `update_outputs` if `u` or `k` changed: `y` is current.
        self.x += h * self.y;
        Ok(())
    }
}

// The models of this library, and the exported fmi2* symbols.
fmi23_export::export_fmus!(Gain);
