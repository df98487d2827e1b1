//! Instructions per step, for valgrind's callgrind (`bench/instructions.sh`): a count that
//! does not move with the machine's load, unlike the criterion times of `bench/criterion/fmi.rs`.
//!
//! `instructions <route> <steps>` runs `steps` steps of one route:
//! * `loop_core/<law>`, `loop_fmi/<law>`: the closed paper loop, quadcore alone or the two FMUs
//!   through the exported C API (`support::core_loop`, `support::fmi_loop`);
//! * `plant_core`, `plant_fmi`: one plant step with its inputs and outputs, replaying a
//!   recorded 2 s of the CGNFTSMC loop cyclically (as `plant_step` in `bench/criterion/fmi.rs`);
//! * `controller_core/<law>`, `controller_fmi/<law>`: one controller sample likewise.
//!
//! The script runs each route at two lengths and divides the difference of the totals by the
//! difference of the lengths, so set-up and recording cancel. Without arguments (`cargo test
//! --benches`) every route runs 20 steps: the smoke test.

#[path = "support/mod.rs"]
mod support;

use std::hint::black_box;

use quadcore::controller::Measurement;
use quadcore::{ControllerParams, PlantParams};
use quadrotor_fmu::models::{Controller, Plant};
use support::*;

const H: f64 = 1e-3;
const RECORDED: usize = 2000;
const LAWS: [(i32, &str); 4] = [(1, "cgnftsmc"), (2, "nftsmc"), (3, "pdeso"), (4, "pid")];

fn law(name: &str) -> i32 {
    match LAWS.iter().find(|(_, n)| *n == name) {
        Some((k, _)) => *k,
        None => panic!("unknown law {name}"),
    }
}

fn plant(route: &str, steps: usize) {
    let rec = record(1, RECORDED, H);
    if route == "plant_core" {
        let mut p = quadcore::Plant::new(PlantParams::default());
        for k in 0..steps {
            let u = &rec.command[k % RECORDED];
            p.input.force_torque = [u[0], u[1], u[2], u[3]];
            p.input.omega = [u[4], u[5], u[6], u[7]];
            p.input.disturbance = rec.disturbance[k % RECORDED];
            p.step(H).expect("step");
            black_box(p.outputs());
        }
    } else {
        let vin = vrs::<Plant, 14>(&PLANT_INPUTS);
        let vout = vrs::<Plant, 12>(&POSE_AND_RATES);
        let mut p = plant_fmu(H, false);
        let (mut pin, mut y) = ([0.0; 14], [0.0; 12]);
        for k in 0..steps {
            pin[..8].copy_from_slice(&rec.command[k % RECORDED]);
            pin[8..].copy_from_slice(&rec.disturbance[k % RECORDED]);
            p.set(&vin, &pin);
            p.step(H);
            p.get(&vout, &mut y);
            black_box(&y);
        }
    }
}

fn controller(route: &str, kind: i32, steps: usize) {
    let rec = record(kind, RECORDED, H);
    if route == "controller_core" {
        let params = ControllerParams {
            kind: quadcore::ControllerKind::from_code(kind).expect("kind"),
            ..Default::default()
        };
        let mut c = quadcore::Controller::new(params);
        for k in 0..steps {
            let r = &rec.reference[k % RECORDED];
            let m = Measurement::from_plant(&rec.plant[k % RECORDED]);
            let o = c.output(r, &m);
            c.advance(r, &m, &o, H);
            black_box(&o);
        }
    } else {
        let vin = vrs::<Controller, 16>(&CONTROLLER_INPUTS);
        let vout = vrs::<Controller, 8>(&COMMAND);
        let mut c = controller_fmu(kind, false);
        let (mut cin, mut cmd) = ([0.0; 16], [0.0; 8]);
        for k in 0..steps {
            let r = &rec.reference[k % RECORDED];
            cin[..3].copy_from_slice(&r.pos);
            cin[3] = r.psi;
            cin[4..].copy_from_slice(&rec.plant[k % RECORDED]);
            c.set(&vin, &cin);
            c.get(&vout, &mut cmd);
            c.step(H);
            black_box(&cmd);
        }
    }
}

fn run(route: &str, steps: usize) {
    let (base, arg) = route.split_once('/').unwrap_or((route, ""));
    match base {
        "loop_core" => {
            black_box(core_loop(law(arg), steps, H));
        }
        "loop_fmi" => {
            let mut ctrl = controller_fmu(law(arg), false);
            let mut plant = plant_fmu(H, false);
            black_box(fmi_loop(
                &mut ctrl,
                &mut plant,
                &LoopVrs::default(),
                steps,
                H,
            ));
        }
        "plant_core" | "plant_fmi" => plant(base, steps),
        "controller_core" | "controller_fmi" => controller(base, law(arg), steps),
        _ => panic!("unknown route {route}"),
    }
}

fn main() {
    let mut smoke: Vec<String> = LAWS
        .iter()
        .flat_map(|(_, l)| {
            ["loop_core", "loop_fmi", "controller_core", "controller_fmi"]
                .map(|r| format!("{r}/{l}"))
        })
        .collect();
    smoke.extend(["plant_core".to_owned(), "plant_fmi".to_owned()]);
    bench_main(run, &smoke);
}
