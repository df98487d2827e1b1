//! Instructions per step of `QuadrotorLoop.fmu`'s traffic, for valgrind's callgrind
//! (`bench/instructions.sh`), beside `bench/criterion/instructions.rs` (a bench of its own because
//! `bench/baseline.sh` builds that one against older trees, which have no sensor FMU).
//!
//! `container loop_container/<law> <steps>` runs `steps` steps of the four FMUs of the container
//! (sensor with the training cases' pose noise, controller, scenario, plant) through the exported
//! C API, one value per `fmi2SetReal`/`fmi2GetReal` as fmucontainer's runtime calls them
//! (`support::container_loop`): the per-call cost of the glue that the tuner pays about a hundred
//! times a step, without the container runtime's own. Without arguments (`cargo test --benches`)
//! each law runs 20 steps: the smoke test.

#[path = "support/mod.rs"]
mod support;

use std::hint::black_box;

use support::*;

const H: f64 = 1e-3;
const LAWS: [(i32, &str); 4] = [(1, "cgnftsmc"), (2, "nftsmc"), (3, "pdeso"), (4, "pid")];

fn run(route: &str, steps: usize) {
    let kind = match route.strip_prefix("loop_container/") {
        Some(law) => match LAWS.iter().find(|(_, n)| *n == law) {
            Some((k, _)) => *k,
            None => panic!("unknown law {law}"),
        },
        None => panic!("unknown route {route}"),
    };
    let mut fmus = [
        sensor_fmu(1e-3, 9201, false),
        controller_fmu(kind, false),
        scenario_fmu(false),
        plant_fmu(H, false),
    ];
    black_box(container_loop(&mut fmus, &Loop4Vrs::default(), steps, H));
}

fn main() {
    let smoke: Vec<String> = LAWS
        .iter()
        .map(|(_, l)| format!("loop_container/{l}"))
        .collect();
    bench_main(run, &smoke);
}
