//! `Passthrough`, the benchmarks' floor (BENCHMARKS.md; never shipped): a model of our own
//! glue, `fmi23-export`, built as its own library, that does no work: 16 Real inputs `u0…u15`,
//! 37 Real outputs `y0…y36` with `y_i = u_(i mod 16)` (direct feedthrough), `fmi2DoStep` does
//! nothing. 16 and 37
//! are the controller's input count and the number of controller outputs the fmpy loop reads per
//! step, so the loop makes the same calls with the same vector lengths over two Passthrough
//! instances as over the controller and the plant (BENCHMARKS.md).

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use fmi23_export::model::{Dependencies, Model, ModelError, Provenance, Variable};
use fmi23_export::table::{Table, Variables};

/// Number of inputs.
pub const INPUTS: usize = 16;
/// Number of outputs.
pub const OUTPUTS: usize = 37;

/// Inputs and their copy, which the outputs read (`y_i = y[i mod 16]`).
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Passthrough {
    u: [f64; INPUTS],
    y: [f64; INPUTS],
}

fn get_u<const I: usize>(m: &Passthrough) -> f64 {
    m.u[I]
}
fn set_u<const I: usize>(m: &mut Passthrough, v: f64) {
    m.u[I] = v;
}
fn get_y<const I: usize>(m: &Passthrough) -> f64 {
    m.y[I % INPUTS]
}

macro_rules! inputs {
    ($t:ident; $($i:literal)*) => {
        $($t.input(concat!("u", $i), "1", "input", get_u::<$i>, set_u::<$i>);)*
    };
}
macro_rules! outputs {
    ($t:ident; $($i:literal)*) => {
        $({
            const U: &[&str] = &[INPUT_NAMES[$i % INPUTS]];
            let deps = Dependencies { step: &[U], init: &[U] };
            $t.output(concat!("y", $i), None, "u_(i mod 16)", deps, get_y::<$i>);
        })*
    };
}

const INPUT_NAMES: [&str; INPUTS] = [
    "u0", "u1", "u2", "u3", "u4", "u5", "u6", "u7", "u8", "u9", "u10", "u11", "u12", "u13", "u14",
    "u15",
];

fn table() -> Variables<Passthrough> {
    let mut t = Table::<Passthrough>::default();
    inputs!(t; 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);
    outputs!(t; 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29
        30 31 32 33 34 35 36);
    t.finish()
}

impl Model for Passthrough {
    const MODEL_IDENTIFIER: &'static str = "Passthrough";
    const GUID: &'static str = "{0b5e7a1d-3c2f-4e8a-9d61-b7f0c4a2e913}";
    const DESCRIPTION: &'static str =
        "Benchmark floor: outputs copy inputs, the step does nothing (not shipped)";
    const PROVENANCE: Provenance = fmi23_export::provenance!();

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Variables<Passthrough>> = OnceLock::new();
        TABLE.get_or_init(table).as_slice()
    }

    fn apply_parameters(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        self.y = self.u;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), ModelError> {
        Ok(())
    }
}

// The one model of this library, and the exported fmi2* symbols.
fmi23_export::export_fmus!(Passthrough);
