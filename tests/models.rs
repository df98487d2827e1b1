//! The shipped models through the exported C functions, in process.

mod common;

use common::*;
use quadcore::scenario::{paper_disturbance, paper_reference};
use quadcore::sim::{run_paper, RunOptions};
use quadcore::{ControllerParams, PlantParams};
use quadrotor_fmu::models::{Controller, Plant};

/// Plant → controller → plant at each communication point, as fmpy's loop does.
fn fmu_loop(steps: usize) -> Vec<[f64; 12]> {
    let mut ctrl = Fmu::initialized::<Controller>();
    let mut plant = Fmu::initialized::<Plant>();
    let plant_out = vrs::<Plant>(&POSE_AND_RATES);
    let mut ctrl_in = vrs::<Controller>(&["x_ref", "y_ref", "z_ref", "psi_ref"]);
    ctrl_in.extend(vrs::<Controller>(&POSE_AND_RATES));
    let ctrl_out = vrs::<Controller>(&["thrust", "tau_x", "tau_y", "tau_z"]);
    let mut plant_in = vrs::<Plant>(&["thrust", "tau_x", "tau_y", "tau_z"]);
    plant_in.extend(vrs::<Plant>(&[
        "d_x", "d_y", "d_z", "d_phi", "d_theta", "d_psi",
    ]));
    let mut log = Vec::with_capacity(steps);
    let h = 1e-3;
    for k in 0..steps {
        let t = k as f64 * h;
        let mut y = [0.0; 12];
        unsafe {
            assert_eq!(
                fmi2GetReal(plant.c, plant_out.as_ptr(), 12, y.as_mut_ptr()),
                OK
            );
            let r = paper_reference(t);
            let mut u_in = vec![r.pos[0], r.pos[1], r.pos[2], r.psi];
            u_in.extend_from_slice(&y);
            assert_eq!(fmi2SetReal(ctrl.c, ctrl_in.as_ptr(), 16, u_in.as_ptr()), OK);
            let mut u = [0.0; 4];
            assert_eq!(
                fmi2GetReal(ctrl.c, ctrl_out.as_ptr(), 4, u.as_mut_ptr()),
                OK
            );
            let mut p_in = u.to_vec();
            p_in.extend_from_slice(&paper_disturbance(t));
            assert_eq!(
                fmi2SetReal(plant.c, plant_in.as_ptr(), 10, p_in.as_ptr()),
                OK
            );
        }
        log.push(y);
        assert_eq!(plant.step(h), OK);
        assert_eq!(ctrl.step(h), OK);
    }
    log
}

#[test]
fn fmu_loop_equals_the_pure_rust_loop_bit_for_bit() {
    let steps = 3000;
    let fmu = fmu_loop(steps);
    let rust = run_paper(
        ControllerParams::default(),
        PlantParams::default(),
        RunOptions {
            stop: steps as f64 * 1e-3,
            ..Default::default()
        },
    );
    assert_eq!(rust.samples.len(), steps);
    for (a, b) in fmu.iter().zip(&rust.samples) {
        assert_eq!(a, &b.plant, "t = {}", b.t);
    }
}

#[test]
fn invalid_tunable_gain_is_discarded_with_the_rule_and_the_run_goes_on() {
    let mut c = Fmu::initialized::<Controller>();
    assert_eq!(c.set_real(vr::<Controller>("z_ref"), 1.0), OK);
    let before = c.real(vr::<Controller>("thrust"));
    // theta.q = 3 with theta.p = 7 gives the paper's 7/3: refused.
    assert_eq!(c.set_integer(vr::<Controller>("theta.q"), 3), DISCARD);
    let msg = c.assert_logged("theta.p");
    assert!(msg.message.contains("p/q < 2"), "{msg:?}");
    assert_eq!(c.get_integer(vr::<Controller>("theta.q")), (OK, 5));
    assert_eq!(c.set_real(vr::<Controller>("x.k1"), -1.0), DISCARD);
    c.assert_logged("x.k1");
    assert_eq!(c.real(vr::<Controller>("thrust")), before);
    assert_eq!(c.step(1e-3), OK);
    // A valid change is taken and acts on the next output.
    assert_eq!(c.set_real(vr::<Controller>("z.k1"), 5.0), OK);
    assert_eq!(c.real(vr::<Controller>("z.k1")), 5.0);
}

#[test]
fn nan_input_is_discarded_and_outputs_stay_finite() {
    let c = Fmu::initialized::<Controller>();
    let thrust = c.real(vr::<Controller>("thrust"));
    assert_eq!(c.set_real(vr::<Controller>("x"), f64::NAN), DISCARD);
    c.assert_logged("x");
    assert_eq!(c.real(vr::<Controller>("x")), 0.0);
    assert_eq!(c.real(vr::<Controller>("thrust")), thrust);
    let p = Fmu::initialized::<Plant>();
    assert_eq!(p.set_real(vr::<Plant>("thrust"), f64::INFINITY), DISCARD);
}

#[test]
fn invalid_start_values_fail_at_exit_initialization() {
    let c = Fmu::new::<Controller>();
    assert_eq!(c.set_integer(vr::<Controller>("controller"), 7), OK);
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(c.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            OK
        );
        assert_eq!(fmi2EnterInitializationMode(c.c), OK);
        assert_eq!(fmi2ExitInitializationMode(c.c), ERROR);
    }
    c.assert_logged("controller");

    let p = Fmu::new::<Plant>();
    assert_eq!(p.set_real(vr::<Plant>("Iy"), -1.0), OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(p.c), OK);
        assert_eq!(fmi2ExitInitializationMode(p.c), ERROR);
    }
    p.assert_logged("Iy");
}

#[test]
fn euler_observer_refuses_a_step_it_cannot_take() {
    let c = Fmu::new::<Controller>();
    assert_eq!(c.set_integer(vr::<Controller>("eso_method"), 2), OK);
    c.init();
    let mut c = c;
    assert_eq!(c.step(1e-3), OK);
    assert_eq!(c.step(0.05), ERROR);
    c.assert_logged("omega_o");
}

#[test]
fn plant_initial_state_parameters_set_the_start() {
    let p = Fmu::new::<Plant>();
    assert_eq!(p.set_real(vr::<Plant>("init.z"), 3.0), OK);
    p.init();
    assert_eq!(p.real(vr::<Plant>("z")), 3.0);
}

#[test]
fn parameters_set_in_one_call_are_validated_together() {
    let c = Fmu::initialized::<Controller>();
    let pq = vrs::<Controller>(&["theta.p", "theta.q"]);
    let get = |c: &Fmu| {
        let mut v = [0i32; 2];
        unsafe { assert_eq!(fmi2GetInteger(c.c, pq.as_ptr(), 2, v.as_mut_ptr()), OK) };
        v
    };
    // 7/5 → 5/3 passes through 5/5 = 1, which alone would be refused.
    let new = [5, 3];
    unsafe { assert_eq!(fmi2SetInteger(c.c, pq.as_ptr(), 2, new.as_ptr()), OK) };
    assert_eq!(get(&c), [5, 3]);
    // 7/3 is refused as a whole; both keep their values.
    let bad = [7, 3];
    unsafe { assert_eq!(fmi2SetInteger(c.c, pq.as_ptr(), 2, bad.as_ptr()), DISCARD) };
    let msg = c.assert_logged("refused together");
    assert!(msg.message.contains("theta.p, theta.q"), "{msg:?}");
    assert_eq!(get(&c), [5, 3]);
    // A call that fails part-way (an output in the list) restores what it had changed.
    let mixed = vrs::<Controller>(&["x.k1", "thrust"]);
    unsafe {
        assert_eq!(
            fmi2SetReal(c.c, mixed.as_ptr(), 2, [0.7, 1.0].as_ptr()),
            ERROR
        )
    };
    assert_eq!(c.real(vr::<Controller>("x.k1")), 0.2);
}

/// design §6 with a zero-order hold: outputs read right after `fmi2DoStep` (no input set since)
/// are the command of the step just taken; setting the inputs again takes the next sample.
#[test]
fn controller_outputs_hold_the_command_of_the_step_until_inputs_are_set() {
    let mut c = Fmu::initialized::<Controller>();
    let (x_ref, z_ref, thrust, tau_y) = (
        vr::<Controller>("x_ref"),
        vr::<Controller>("z_ref"),
        vr::<Controller>("thrust"),
        vr::<Controller>("tau_y"),
    );
    assert_eq!(c.set_real(x_ref, 1.0), OK);
    assert_eq!(c.set_real(z_ref, 2.0), OK);
    for _ in 0..50 {
        let held = [c.real(thrust), c.real(tau_y)];
        assert_eq!(c.step(H), OK);
        // After the step: still the command computed before it, bit for bit.
        assert_eq!([c.real(thrust), c.real(tau_y)], held);
        // The same inputs set again: a new sample from the advanced TD/ESO state.
        assert_eq!(c.set_real(x_ref, 1.0), OK);
        assert_eq!(c.set_real(z_ref, 2.0), OK);
    }
    let sampled = [c.real(thrust), c.real(tau_y)];
    assert_eq!(c.step(H), OK);
    assert_eq!(c.set_real(x_ref, 1.0), OK);
    assert_ne!([c.real(thrust), c.real(tau_y)], sampled);
}
