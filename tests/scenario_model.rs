//! The shipped `QuadrotorScenario` model through the exported C functions, in process: its
//! profiles against quadcore's, the online metrics against hand arithmetic and against the
//! pure-Rust closed loop, and its statuses.

mod common;

use common::*;
use quadcore::scenario::{tilt, Profile, RandomTrajectory, Scenario as Kind, RANDOM_DEFAULT_SEED};
use quadcore::sim::{run_paper, RunOptions};
use quadcore::{ControllerParams, PlantParams};
use quadrotor_fmu::models::{Controller, Plant, Scenario};

const POSE: [&str; 6] = ["x", "y", "z", "phi", "theta", "psi"];
const COMMAND: [&str; 4] = ["thrust", "tau_x", "tau_y", "tau_z"];
const ROTORS: [&str; 4] = ["omega_1", "omega_2", "omega_3", "omega_4"];
const PROFILE: [&str; 10] = [
    "x_ref", "y_ref", "z_ref", "psi_ref", "d_x", "d_y", "d_z", "d_phi", "d_theta", "d_psi",
];
const METRICS: [&str; 12] = [
    "ise.x",
    "ise.y",
    "ise.z",
    "chatter",
    "peak_tilt",
    "max_error",
    "rms.x",
    "rms.y",
    "rms.z",
    "peak_thrust",
    "rms.norm",
    "rotor_jitter",
];

fn reals(f: &Fmu, vrs: &[u32]) -> Vec<f64> {
    let mut v = vec![f64::NAN; vrs.len()];
    unsafe {
        assert_eq!(
            fmi2GetReal(f.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()),
            OK,
            "{:?}",
            f.logs()
        )
    };
    v
}

fn set_reals(f: &Fmu, vrs: &[u32], values: &[f64]) {
    assert_eq!(vrs.len(), values.len());
    unsafe {
        assert_eq!(
            fmi2SetReal(f.c, vrs.as_ptr(), vrs.len(), values.as_ptr()),
            OK
        )
    };
}

/// An initialized scenario instance with `scenario = code`.
fn scenario(code: i32) -> Fmu {
    let f = Fmu::new::<Scenario>();
    assert_eq!(f.set_integer(vr::<Scenario>("scenario"), code), OK);
    f.init();
    f
}

/// quadcore's `[x_ref, y_ref, z_ref, psi_ref, d1..d6]` at `t` (the random scenario's draw of
/// the default seed).
fn expected(kind: Kind, t: f64) -> Vec<f64> {
    expected_seeded(kind, RANDOM_DEFAULT_SEED, t)
}

fn expected_seeded(kind: Kind, seed: i32, t: f64) -> Vec<f64> {
    let p = Profile::new(kind, seed);
    let r = p.reference(t);
    let mut v = vec![r.pos[0], r.pos[1], r.pos[2], r.psi];
    v.extend_from_slice(&p.disturbance(t));
    v
}

#[test]
fn every_scenario_outputs_quadcores_profiles_at_the_communication_point() {
    let profile = vrs::<Scenario>(&PROFILE);
    let h = 0.01;
    for kind in Kind::ALL {
        let mut f = scenario(kind.code());
        let stop = vrs::<Scenario>(&["stop_time"]);
        assert_eq!(reals(&f, &stop), [kind.stop()], "{}", kind.name());
        // Before the first step: the start time; after fmi2DoStep(t, h): t + h (as computed
        // in floating point, so t accumulates like a master's time).
        let mut t = 0.0;
        for _ in 0..=2100 {
            let got = reals(&f, &profile);
            let want = expected(kind, t);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&got), bits(&want), "{} at t = {t}", kind.name());
            assert_eq!(f.do_step(t, h), OK);
            t += h;
        }
        // Any step size: the outputs name the time t + h.
        let end = 3000.0 * h;
        assert_eq!(f.do_step(t, end - t), OK);
        assert_eq!(reals(&f, &profile), expected(kind, t + (end - t)));
        f.t = end;
    }
}

#[test]
fn the_random_scenario_serves_the_draw_of_its_seed() {
    let profile = vrs::<Scenario>(&PROFILE);
    let seed = vr::<Scenario>("seed");
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let mut runs = Vec::new();
    for s in [1, 2, 1, -7] {
        let f = Fmu::new::<Scenario>();
        assert_eq!(f.set_integer(vr::<Scenario>("scenario"), 6), OK);
        assert_eq!(f.set_integer(seed, s), OK);
        f.init();
        assert_eq!(reals(&f, &vrs::<Scenario>(&["stop_time"])), [40.0]);
        let h = 0.05;
        let mut t = 0.0;
        let mut log = Vec::new();
        for _ in 0..=400 {
            let got = reals(&f, &profile);
            assert_eq!(
                bits(&got),
                bits(&expected_seeded(Kind::Random, s, t)),
                "seed {s} t {t}"
            );
            log.push(got);
            assert_eq!(f.do_step(t, h), OK);
            t += h;
        }
        // The seed is fixed once initialized.
        assert_eq!(f.set_integer(seed, 3), ERROR);
        f.assert_logged("fixed parameters");
        runs.push(log);
    }
    // The same seed, the same trajectory (another instance); another seed, another one.
    assert_eq!(runs[0], runs[2]);
    assert_ne!(runs[0], runs[1]);
    assert_ne!(runs[0], runs[3]);
    // Starts at the hover point; no disturbance.
    assert_eq!(
        runs[1][0],
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    );
    assert!(runs[1].iter().all(|v| v[4..] == [0.0; 6]));
    // The default seed is RANDOM_DEFAULT_SEED's draw; after fmi2Reset the seed as set again.
    let f = scenario(6);
    assert_eq!(
        bits(&reals(&f, &profile)),
        bits(&expected_seeded(Kind::Random, RANDOM_DEFAULT_SEED, 0.0))
    );
    let f = Fmu::new::<Scenario>();
    assert_eq!(f.set_integer(vr::<Scenario>("scenario"), 6), OK);
    assert_eq!(f.set_integer(seed, 2), OK);
    f.init();
    assert_eq!(f.do_step(0.0, 20.0), OK);
    let at20 = RandomTrajectory::new(2).reference(20.0);
    assert_eq!(
        reals(&f, &profile)[..4],
        [at20.pos[0], at20.pos[1], at20.pos[2], at20.psi]
    );
    // fmi2Reset: every variable back to its start value (scenario 1, seed 1), set again.
    unsafe {
        assert_eq!(fmi2Reset(f.c), OK);
    }
    assert_eq!(f.set_integer(vr::<Scenario>("scenario"), 6), OK);
    assert_eq!(f.set_integer(seed, 5), OK);
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(f.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            OK
        );
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), OK);
    }
    assert_eq!(f.do_step(0.0, 20.0), OK);
    let at20 = RandomTrajectory::new(5).reference(20.0);
    assert_eq!(
        reals(&f, &profile)[..4],
        [at20.pos[0], at20.pos[1], at20.pos[2], at20.psi]
    );
}

#[test]
fn metrics_after_four_steps_equal_the_hand_computation() {
    // Hover: reference (0, 0, 1) at every t; steps of h = 0.5; chatter from t = 0.5, RMS from 1.
    let f = Fmu::new::<Scenario>();
    assert_eq!(f.set_integer(vr::<Scenario>("scenario"), 2), OK);
    assert_eq!(f.set_real(vr::<Scenario>("chatter_start"), 0.5), OK);
    assert_eq!(f.set_real(vr::<Scenario>("rms_start"), 1.0), OK);
    f.init();
    let inputs = vrs::<Scenario>(&[
        "x", "y", "z", "phi", "theta", "psi", "thrust", "tau_x", "tau_y", "tau_z", "omega_1",
        "omega_2", "omega_3", "omega_4",
    ]);
    let metrics = vrs::<Scenario>(&METRICS);
    // Before any step every metric is 0.
    assert_eq!(reals(&f, &metrics), [0.0; 12]);
    #[rustfmt::skip]
    let rows: [[f64; 14]; 4] = [
        // x,   y,    z,   phi, theta, psi, f,    tau_x, tau_y, tau_z, omega_1..4
        [1.0,  0.0,  0.0, 0.0, 0.0,   0.0, 20.0, 1.0,   0.0,   0.0,   400.0, 400.0, 400.0, 400.0],  // e = (−1, 0, 1)
        [0.0, -1.0,  1.0, 0.3, 0.0,   0.2, 25.0, -1.0,  2.0,   0.5,   401.0, 398.0, 400.0, 400.5],  // e = (0, 1, 0)
        [2.0,  0.0,  0.5, 0.0, -0.1,  0.0, 22.0, -1.0,  2.0,   0.5,   401.0, 398.0, 400.0, 400.5],  // e = (−2, 0, 0.5)
        [0.0,  0.5,  1.0, 0.0, 0.0,   0.0, 21.0, 0.0,   0.0,   0.0,   400.0, 400.0, 400.0, 400.0],  // e = (0, −0.5, 0)
    ];
    for (k, row) in rows.iter().enumerate() {
        set_reals(&f, &inputs, row);
        assert_eq!(f.do_step(k as f64 * 0.5, 0.5), OK);
    }
    let m = reals(&f, &metrics);
    // ISE x = (1 + 0 + 4 + 0)·0.5 = 2.5; y = (0 + 1 + 0 + 0.25)·0.5 = 0.625;
    // z = (1 + 0 + 0.25 + 0)·0.5 = 0.625.
    assert_eq!(m[0..3], [2.5, 0.625, 0.625]);
    // Chatter over k = 1, 2, 3 (t_k ≥ 0.5): (2 + 2 + 0.5) + 0 + (1 + 2 + 0.5) = 8, mean 8/3.
    assert!((m[3] - 8.0 / 3.0).abs() < 1e-15, "{}", m[3]);
    // Peak tilt acos(cos 0.3·cos 0) = 0.3 (the 0.1 pitch is smaller); max |e| = 2.
    assert!((m[4] - 0.3).abs() < 1e-15, "{}", m[4]);
    assert_eq!(m[5], 2.0);
    // RMS over t_k ≥ 1 (k = 2, 3): x sqrt(4/2) = √2, y sqrt(0.25/2), z sqrt(0.25/2).
    assert!((m[6] - 2f64.sqrt()).abs() < 1e-15);
    assert!((m[7] - 0.125f64.sqrt()).abs() < 1e-15);
    assert!((m[8] - 0.125f64.sqrt()).abs() < 1e-15);
    // Peak thrust 25.
    assert_eq!(m[9], 25.0);
    // RMS of |e| over k = 2, 3: |e|² = 4 + 0.25 and 0.25, mean 2.25, root 1.5.
    assert_eq!(m[10], 1.5);
    // Rotor jitter over k = 1, 2, 3: (1 + 2 + 0 + 0.5) + 0 + (1 + 2 + 0 + 0.5) = 7, mean 7/3.
    assert!((m[11] - 7.0 / 3.0).abs() < 1e-13, "{}", m[11]);
}

/// One logged step: `(t_k, reference, pose, command)`.
type Row = (f64, Vec<f64>, Vec<f64>, Vec<f64>);

/// Scenario (paper) → controller ↔ plant through the C API, as an FMI master would wire it.
#[test]
fn closed_loop_metrics_equal_the_pure_rust_loop() {
    let steps = 3000;
    let h = 1e-3;
    let mut ctrl = Fmu::initialized::<Controller>();
    let mut plant = Fmu::initialized::<Plant>();
    let mut scen = Fmu::new::<Scenario>();
    // Window starts between two samples (the accumulated time is not k·h to the bit).
    let (chatter_start, rms_start) = (0.9995, 1.9995);
    assert_eq!(
        scen.set_real(vr::<Scenario>("chatter_start"), chatter_start),
        OK
    );
    assert_eq!(scen.set_real(vr::<Scenario>("rms_start"), rms_start), OK);
    scen.init();
    let plant_out = vrs::<Plant>(&POSE);
    let scen_ref = vrs::<Scenario>(&["x_ref", "y_ref", "z_ref", "psi_ref"]);
    let scen_d = vrs::<Scenario>(&["d_x", "d_y", "d_z", "d_phi", "d_theta", "d_psi"]);
    let mut scen_in = vrs::<Scenario>(&POSE);
    scen_in.extend(vrs::<Scenario>(&COMMAND));
    scen_in.extend(vrs::<Scenario>(&ROTORS));
    let mut ctrl_in = vrs::<Controller>(&["x_ref", "y_ref", "z_ref", "psi_ref"]);
    ctrl_in.extend(vrs::<Controller>(&POSE));
    let ctrl_out = vrs::<Controller>(&COMMAND);
    let ctrl_rotors = vrs::<Controller>(&ROTORS);
    let mut plant_in = vrs::<Plant>(&COMMAND);
    plant_in.extend(vrs::<Plant>(&[
        "d_x", "d_y", "d_z", "d_phi", "d_theta", "d_psi",
    ]));
    // Log (t_k, reference, pose, command) as the master sees them.
    let mut log: Vec<Row> = Vec::with_capacity(steps);
    for _ in 0..steps {
        let y = reals(&plant, &plant_out);
        let r = reals(&scen, &scen_ref);
        let d = reals(&scen, &scen_d);
        set_reals(&ctrl, &ctrl_in, &[r.clone(), y.clone()].concat());
        let u = reals(&ctrl, &ctrl_out);
        let w = reals(&ctrl, &ctrl_rotors);
        set_reals(&plant, &plant_in, &[u.clone(), d].concat());
        set_reals(&scen, &scen_in, &[y.clone(), u.clone(), w.clone()].concat());
        log.push((scen.t, r, y, [u, w].concat()));
        assert_eq!(plant.step(h), OK);
        assert_eq!(ctrl.step(h), OK);
        assert_eq!(scen.step(h), OK);
    }
    let m = reals(&scen, &vrs::<Scenario>(&METRICS));
    // The metrics from the log, in the model's order of operations: bit for bit.
    let (mut ise, mut max_error, mut peak_tilt, mut peak_thrust) = ([0.0; 3], 0.0f64, 0.0f64, 0.0);
    let (mut rms_sum, mut rms_n, mut chatter_sum, mut chatter_n) = ([0.0; 3], 0, 0.0, 0);
    let mut jitter_sum = 0.0;
    for (k, (t, r, y, u)) in log.iter().enumerate() {
        for i in 0..3 {
            let e = r[i] - y[i];
            ise[i] += e * e * h;
            max_error = max_error.max(e.abs());
            if *t >= rms_start {
                rms_sum[i] += e * e;
            }
        }
        rms_n += usize::from(*t >= rms_start);
        peak_tilt = peak_tilt.max(tilt(y[3], y[4]));
        peak_thrust = if k == 0 {
            u[0]
        } else {
            f64::max(peak_thrust, u[0])
        };
        if k > 0 && *t >= chatter_start {
            let v = &log[k - 1].3;
            chatter_sum += (u[1] - v[1]).abs() + (u[2] - v[2]).abs() + (u[3] - v[3]).abs();
            jitter_sum += (u[4] - v[4]).abs()
                + (u[5] - v[5]).abs()
                + (u[6] - v[6]).abs()
                + (u[7] - v[7]).abs();
            chatter_n += 1;
        }
    }
    assert_eq!(m[0..3], ise);
    assert_eq!(m[3], chatter_sum / chatter_n as f64);
    assert_eq!((chatter_n, rms_n), (2000, 1000));
    assert!(m[3] > 0.0);
    assert_eq!(m[4], peak_tilt);
    assert!(peak_tilt > 0.1, "{peak_tilt}");
    assert_eq!(m[5], max_error);
    assert_eq!(m[6..9], rms_sum.map(|s| (s / rms_n as f64).sqrt()));
    assert_eq!(m[9], peak_thrust);
    let norm = ((rms_sum[0] + rms_sum[1] + rms_sum[2]) / rms_n as f64).sqrt();
    assert_eq!(m[10], norm);
    assert_eq!(m[11], jitter_sum / chatter_n as f64);
    assert!(m[11] > 0.0);
    // The loop is the pure-Rust loop up to the rounding of the accumulated time (t_k = k·h
    // there), which the sliding-mode loops amplify to ~1e-14.
    let rust = run_paper(
        ControllerParams::default(),
        PlantParams::default(),
        RunOptions {
            stop: steps as f64 * h,
            ..Default::default()
        },
    );
    for i in 0..3 {
        assert!(
            (m[i] - rust.ise[i]).abs() <= 1e-9 * rust.ise[i],
            "{m:?} {:?}",
            rust.ise
        );
    }
    let rms = rust.rms(rms_start, f64::INFINITY);
    for i in 0..3 {
        assert!((m[6 + i] - rms[i]).abs() <= 1e-9 * rms[i], "{m:?} {rms:?}");
    }
}

#[test]
fn disturbance_switch_and_tunable_gain() {
    let d = vrs::<Scenario>(&["d_x", "d_z", "d_phi"]);
    // Paper at t = 0: d_x 0, d_z −2, d_phi 0.2.
    let mut f = scenario(1);
    assert_eq!(reals(&f, &d), [0.0, -2.0, 0.2]);
    assert_eq!(f.set_real(vr::<Scenario>("disturbance_gain"), 2.0), OK);
    assert_eq!(reals(&f, &d), [0.0, -4.0, 0.4]);
    assert_eq!(f.step(1e-3), OK);
    // t = 1 ms: d_z = 2·(−2 + 0.02·0.001).
    assert_eq!(reals(&f, &d), [0.0, 2.0 * (-2.0 + 0.02 * 1e-3), 0.4]);
    // Fixed parameters cannot change once initialized.
    assert_eq!(f.set_boolean(vr::<Scenario>("disturbance"), false), ERROR);
    let msg = f.assert_logged("fixed parameters");
    assert!(msg.message.contains("disturbance"), "{msg:?}");
    // The calculated parameter cannot be set at all.
    let g = Fmu::new::<Scenario>();
    assert_eq!(g.set_real(vr::<Scenario>("stop_time"), 1.0), ERROR);
    g.assert_logged("stop_time");

    let off = Fmu::new::<Scenario>();
    assert_eq!(off.set_boolean(vr::<Scenario>("disturbance"), false), OK);
    off.init();
    assert_eq!(reals(&off, &d), [0.0; 3]);
    // The reference is unaffected.
    assert_eq!(
        reals(&off, &vrs::<Scenario>(&["x_ref", "z_ref"])),
        [1.0, 2.0]
    );
}

#[test]
fn start_time_sets_the_first_communication_point() {
    let f = Fmu::new::<Scenario>();
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(f.c, fmi2False, 0.0, 12.0, fmi2False, 0.0),
            OK
        );
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), OK);
    }
    assert_eq!(
        reals(&f, &vrs::<Scenario>(&PROFILE)),
        expected(Kind::Paper, 12.0)
    );
    assert_eq!(f.do_step(12.0, 0.5), OK);
    assert_eq!(
        reals(&f, &vrs::<Scenario>(&PROFILE)),
        expected(Kind::Paper, 12.5)
    );
    // fmi2Reset goes back to t = 0.
    unsafe {
        assert_eq!(fmi2Reset(f.c), OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), OK);
    }
    assert_eq!(
        reals(&f, &vrs::<Scenario>(&PROFILE)),
        expected(Kind::Paper, 0.0)
    );
    assert_eq!(reals(&f, &vrs::<Scenario>(&METRICS)), [0.0; 12]);
}

#[test]
fn invalid_scenario_fails_at_exit_initialization_naming_the_variable() {
    for bad in [0, 7, -1] {
        let f = Fmu::new::<Scenario>();
        assert_eq!(f.set_integer(vr::<Scenario>("scenario"), bad), OK);
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(f.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                OK
            );
            assert_eq!(fmi2EnterInitializationMode(f.c), OK);
            assert_eq!(fmi2ExitInitializationMode(f.c), ERROR);
        }
        let msg = f.assert_logged("scenario");
        assert!(
            msg.message.contains(&format!("value {bad} is not 1")),
            "{msg:?}"
        );
    }
}

#[test]
fn nan_input_is_discarded_and_the_metrics_stay_as_they_were() {
    let mut f = scenario(2);
    let x = vr::<Scenario>("x");
    assert_eq!(f.set_real(x, 0.5), OK);
    assert_eq!(f.set_real(x, f64::NAN), DISCARD);
    f.assert_logged("x");
    assert_eq!(f.set_real(vr::<Scenario>("tau_x"), f64::INFINITY), DISCARD);
    assert_eq!(f.real(x), 0.5);
    assert_eq!(f.step(0.1), OK);
    // e_x = 0 − 0.5 = −0.5, e_z = 1 − 0: ISE x = 0.25·0.1, z = 1·0.1.
    let ise = reals(&f, &vrs::<Scenario>(&["ise.x", "ise.y", "ise.z"]));
    assert_eq!(ise, [0.25 * 0.1, 0.0, 0.1]);
}

#[test]
fn huge_inputs_that_overflow_the_metrics_fail_the_step_and_keep_them() {
    let mut f = scenario(2);
    assert_eq!(f.step(0.1), OK);
    let metrics = vrs::<Scenario>(&METRICS);
    let before = reals(&f, &metrics);
    assert_eq!(f.set_real(vr::<Scenario>("x"), 1e300), OK);
    assert_eq!(f.do_step(0.1, 0.1), ERROR);
    f.assert_logged("non-finite");
    assert_eq!(reals(&f, &metrics), before);
}
