//! The per-step path allocates nothing: `fmi2SetReal`, `fmi2GetReal` and `fmi2DoStep` of every
//! shipped model (and of the glue's feedthrough test model `Echo`), in every mode that changes
//! the code path, counted by a global allocator that counts the calls made on the current thread.

#[path = "../bench/criterion/support/mod.rs"]
mod support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use quadrotor_fmu::fmi::model::Model;
use quadrotor_fmu::fmi::test_models::Echo;
use quadrotor_fmu::models::{Controller, Plant, Scenario, Sensor};
use support::*;

struct Counting;

thread_local! {
    static CALLS: Cell<u64> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: the slot may be gone while the thread is being torn down.
    let _ = CALLS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: forwards to the system allocator; counting touches no heap.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, forwarded.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f` on this thread.
fn allocations(f: impl FnOnce()) -> u64 {
    let before = CALLS.with(Cell::get);
    f();
    CALLS.with(Cell::get) - before
}

const H: f64 = 1e-3;
const STEPS: usize = 2000;

/// `STEPS` steps of `inst`: set `inputs` to `values(k)`, get every Real output, step.
fn steps<M: Model>(inst: &mut Inst, inputs: &[u32], values: impl Fn(usize, &mut [f64])) -> u64 {
    let outputs = real_outputs::<M>();
    let mut vin = vec![0.0; inputs.len()];
    let mut vout = vec![0.0; outputs.len()];
    // Warm-up outside the count (nothing lazy is expected, but the count should not depend on it).
    values(0, &mut vin);
    inst.set(inputs, &vin);
    inst.get(&outputs, &mut vout);
    inst.step(H);
    allocations(|| {
        for k in 1..STEPS {
            values(k, &mut vin);
            inst.set(inputs, &vin);
            inst.get(&outputs, &mut vout);
            inst.step(H);
            // Outputs read after the step too (the zero-order hold path).
            inst.get(&outputs, &mut vout);
        }
    })
}

/// Inputs of a controller: the paper reference and a pose near it.
fn controller_inputs(k: usize, v: &mut [f64]) {
    let t = k as f64 * H;
    let r = quadcore::scenario::paper_reference(t);
    v[..3].copy_from_slice(&r.pos);
    v[3] = r.psi;
    for (i, x) in v.iter_mut().enumerate().skip(10) {
        *x = 0.01 * (t + i as f64).sin();
    }
    v[7..10].copy_from_slice(&[0.01 * t.sin(), -0.01 * t.cos(), 0.5 * t.sin()]);
    v[4..7].copy_from_slice(&[r.pos[0] - 0.01, r.pos[1], r.pos[2] - 0.02]);
}

#[test]
fn the_counter_counts() {
    let n = allocations(|| {
        let v: Vec<u64> = Vec::with_capacity(3);
        std::hint::black_box(v);
    });
    assert_eq!(n, 1);
    // ... and sees what the library allocates behind the C API (an FMU state is boxed).
    let c = controller_fmu(1, false);
    let mut state = None;
    let n = allocations(|| state = Some(c.save()));
    assert!(n > 0, "fmi2GetFMUstate allocated nothing?");
    c.free_state(state.expect("saved"));
}

#[test]
fn controller_steps_allocate_nothing() {
    let vin = vrs::<Controller, 16>(&CONTROLLER_INPUTS);
    for logging_on in [false, true] {
        for kind in 1..=4 {
            let mut c = controller_fmu(kind, logging_on);
            let n = steps::<Controller>(&mut c, &vin, controller_inputs);
            assert_eq!(
                n, 0,
                "controller {kind}, logging {logging_on}: {n} allocations"
            );
        }
        // Saturation-aware allocation with a motor-lag estimate: another code path.
        let mut c = Inst::ready::<Controller>(logging_on, |i| {
            i.set_boolean(vr::<Controller>("allocation"), true);
            i.set(&[vr::<Controller>("motor_tau")], &[0.0125]);
        });
        let n = steps::<Controller>(&mut c, &vin, controller_inputs);
        assert_eq!(n, 0, "controller with allocation: {n} allocations");
    }
}

#[test]
fn plant_steps_allocate_nothing() {
    let vin = vrs::<Plant, 14>(&PLANT_INPUTS);
    let hover = (2.0f64 * 9.81 / (4.0 * 8e-6)).sqrt();
    let inputs = |k: usize, v: &mut [f64]| {
        let t = k as f64 * H;
        v[0] = 19.62 + 0.1 * t.sin();
        v[1..4].copy_from_slice(&[0.01 * t.cos(), -0.01 * t.sin(), 0.0]);
        v[4..8].copy_from_slice(&[hover + 1.0, hover - 1.0, hover + 1.0, hover - 1.0]);
        v[8..].copy_from_slice(&quadcore::scenario::paper_disturbance(t));
    };
    for logging_on in [false, true] {
        for (mode, motor_tau, substep) in [
            (1, 0.0, 1e-3),
            (1, 0.0, 1e-4),
            (2, 0.0, 1e-3),
            (2, 0.02, 5e-4),
        ] {
            let mut p = Inst::ready::<Plant>(logging_on, |i| {
                i.set_integer(vr::<Plant>("input_mode"), mode);
                i.set(
                    &[vr::<Plant>("motor_tau"), vr::<Plant>("max_substep")],
                    &[motor_tau, substep],
                );
            });
            let n = steps::<Plant>(&mut p, &vin, inputs);
            assert_eq!(n, 0, "plant mode {mode} tau {motor_tau}: {n} allocations");
        }
    }
}

#[test]
fn scenario_steps_allocate_nothing() {
    let vin = vrs::<Scenario, 14>(&SCENARIO_INPUTS);
    let inputs = |k: usize, v: &mut [f64]| {
        let t = k as f64 * H;
        for (i, x) in v.iter_mut().enumerate() {
            *x = (t * (i + 1) as f64).sin();
        }
    };
    for logging_on in [false, true] {
        for code in 1..=6 {
            let mut s = Inst::ready::<Scenario>(logging_on, |i| {
                i.set_integer(vr::<Scenario>("scenario"), code)
            });
            let n = steps::<Scenario>(&mut s, &vin, inputs);
            assert_eq!(n, 0, "scenario {code}: {n} allocations");
        }
    }
}

#[test]
fn sensor_steps_allocate_nothing() {
    let vin = vrs::<Sensor, 12>(&POSE_AND_RATES);
    let inputs = |k: usize, v: &mut [f64]| {
        let t = k as f64 * H;
        for (i, x) in v.iter_mut().enumerate() {
            *x = (t * (i + 1) as f64).sin();
        }
    };
    for logging_on in [false, true] {
        // Pass-through (the defaults), then noise and bias on every axis.
        for (sigma, bias) in [(0.0, 0.0), (1e-3, 1e-2)] {
            let mut s = Inst::ready::<Sensor>(logging_on, |i| {
                for axis in POSE_AND_RATES {
                    i.set(
                        &[
                            vr::<Sensor>(&format!("sigma.{axis}")),
                            vr::<Sensor>(&format!("bias.{axis}")),
                        ],
                        &[sigma, bias],
                    );
                }
                i.set_integer(vr::<Sensor>("seed"), 77);
            });
            let n = steps::<Sensor>(&mut s, &vin, inputs);
            assert_eq!(n, 0, "sensor sigma {sigma}: {n} allocations");
        }
    }
}

#[test]
fn feedthrough_steps_allocate_nothing() {
    // The glue alone (the benchmarks' floor, crates/passthrough-fmu, is the same glue).
    let vin = [vr::<Echo>("a")];
    for logging_on in [false, true] {
        let mut e = Inst::ready::<Echo>(logging_on, |_| {});
        let n = steps::<Echo>(&mut e, &vin, |k, v| v.fill(k as f64));
        assert_eq!(n, 0, "echo, logging {logging_on}: {n} allocations");
    }
}

#[test]
fn closed_loops_through_the_c_api_allocate_nothing() {
    let v = LoopVrs::default();
    let (mut ctrl, mut plant) = (controller_fmu(1, false), plant_fmu(1e-3, false));
    let n = allocations(|| {
        std::hint::black_box(fmi_loop(&mut ctrl, &mut plant, &v, STEPS, H));
    });
    assert_eq!(n, 0, "two-FMU loop: {n} allocations");
    let v3 = Loop3Vrs::default();
    let mut scen = scenario_fmu(false);
    let (mut ctrl, mut plant) = (controller_fmu(1, false), plant_fmu(1e-3, false));
    let n = allocations(|| {
        std::hint::black_box(fmi_loop3(&mut scen, &mut ctrl, &mut plant, &v3, STEPS, H));
    });
    assert_eq!(n, 0, "three-FMU loop: {n} allocations");
}

#[test]
fn fmi3_controller_steps_allocate_nothing() {
    use quadrotor_fmu::c_api3::*;
    use quadrotor_fmu::fmi::types3::fmi3Status::fmi3OK;
    let token = std::ffi::CString::new(Controller::GUID).expect("no NUL");
    let null = core::ptr::null_mut();
    // SAFETY: valid strings, no callbacks (FMI 3.0 allows a NULL logMessage), no arrays.
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"c3".as_ptr(),
            token.as_ptr(),
            core::ptr::null(),
            0,
            0,
            0,
            0,
            core::ptr::null(),
            0,
            null,
            None,
            None,
        )
    };
    assert!(!c.is_null());
    let vin = vrs::<Controller, 16>(&CONTROLLER_INPUTS);
    let outputs = real_outputs::<Controller>();
    let (mut v, mut out) = (vec![0.0; vin.len()], vec![0.0; outputs.len()]);
    let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
    // SAFETY: `c` is live; every array is as long as its count; the out-pointers are valid.
    let mut step = |k: usize| unsafe {
        controller_inputs(k, &mut v);
        assert_eq!(
            fmi3SetFloat64(c, vin.as_ptr(), vin.len(), v.as_ptr(), v.len()),
            fmi3OK
        );
        let n = outputs.len();
        assert_eq!(
            fmi3GetFloat64(c, outputs.as_ptr(), n, out.as_mut_ptr(), n),
            fmi3OK
        );
        let t = (k - 1) as f64 * H;
        let s = fmi3DoStep(c, t, H, 0, &mut e, &mut term, &mut early, &mut last);
        assert_eq!(s, fmi3OK);
        // One value at a time, as fmucontainer-like masters read: the per-step path.
        for vr in &outputs {
            assert_eq!(fmi3GetFloat64(c, vr, 1, out.as_mut_ptr(), 1), fmi3OK);
        }
    };
    // SAFETY: `c` is live and in Instantiated, then Initialization Mode.
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
    }
    step(1);
    let n = allocations(|| (2..STEPS).for_each(&mut step));
    assert_eq!(n, 0, "FMI 3.0 controller: {n} allocations");
    // SAFETY: `c` is live and not used afterwards.
    unsafe { fmi3FreeInstance(c) };
}

/// The Model Exchange path of an integrator step, FMI 2.0 and 3.0: `fmi2SetTime`, inputs,
/// `fmi2SetContinuousStates`, `fmi2GetDerivatives`, `fmi2GetContinuousStates`,
/// `fmi2CompletedIntegratorStep` and the outputs (and their `fmi3` namesakes), in both input
/// modes, allocate nothing.
#[test]
fn model_exchange_steps_allocate_nothing() {
    use quadrotor_fmu::c_api::*;
    use quadrotor_fmu::c_api3::*;
    use quadrotor_fmu::fmi::testing::TestLogger;
    use quadrotor_fmu::fmi::types::*;
    use quadrotor_fmu::fmi::types3::fmi3Status;
    const N: usize = 16;
    let vin = vrs::<Plant, 14>(&PLANT_INPUTS);
    let outputs = real_outputs::<Plant>();
    let token = std::ffi::CString::new(Plant::GUID).unwrap();
    for (mode, motor_tau) in [(1, 0.0), (2, 0.02)] {
        let log = TestLogger::new();
        let callbacks = log.callbacks();
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c2 = unsafe {
            fmi2Instantiate(
                c"me".as_ptr(),
                fmi2ModelExchange,
                token.as_ptr(),
                std::ptr::null(),
                &callbacks,
                fmi2False,
                fmi2True,
            )
        };
        // SAFETY: as above; no logger.
        let c3 = unsafe {
            fmi3InstantiateModelExchange(
                c"me3".as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                0,
                1,
                std::ptr::null_mut(),
                None,
            )
        };
        assert!(!c2.is_null() && !c3.is_null());
        let (imode, tau) = (vr::<Plant>("input_mode"), vr::<Plant>("motor_tau"));
        let mut flags = [false; 5];
        let mut next = 0.0;
        // SAFETY: live instances, valid arrays.
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(c2, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                fmi2Status::fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(c2), fmi2Status::fmi2OK);
            assert_eq!(fmi2SetInteger(c2, &imode, 1, &mode), fmi2Status::fmi2OK);
            assert_eq!(fmi2SetReal(c2, &tau, 1, &motor_tau), fmi2Status::fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c2), fmi2Status::fmi2OK);
            assert_eq!(fmi2EnterContinuousTimeMode(c2), fmi2Status::fmi2OK);
            assert_eq!(
                fmi3EnterInitializationMode(c3, 0, 0.0, 0.0, 0, 0.0),
                fmi3Status::fmi3OK
            );
            assert_eq!(fmi3SetInt32(c3, &imode, 1, &mode, 1), fmi3Status::fmi3OK);
            assert_eq!(
                fmi3SetFloat64(c3, &tau, 1, &motor_tau, 1),
                fmi3Status::fmi3OK
            );
            assert_eq!(fmi3ExitInitializationMode(c3), fmi3Status::fmi3OK);
            let [a, b, d, e, g] = &mut flags;
            assert_eq!(
                fmi3UpdateDiscreteStates(c3, a, b, d, e, g, &mut next),
                fmi3Status::fmi3OK
            );
            assert_eq!(fmi3EnterContinuousTimeMode(c3), fmi3Status::fmi3OK);
        }
        let hover = (2.0f64 * 9.81 / (4.0 * 8e-6)).sqrt();
        let mut u = [0.0; 14];
        let (mut x, mut dx, mut y) = ([0.0; N], [0.0; N], vec![0.0; outputs.len()]);
        let (mut enter, mut stop) = (fmi2False, fmi2False);
        let (mut enter3, mut stop3) = (false, false);
        let n = allocations(|| {
            for k in 0..STEPS {
                let t = k as f64 * H;
                u[0] = 19.62 + 0.1 * t.sin();
                u[4..8].copy_from_slice(&[hover + 1.0, hover - 1.0, hover + 1.0, hover - 1.0]);
                // SAFETY: live instances, arrays of the lengths passed.
                unsafe {
                    assert_eq!(fmi2SetTime(c2, t), fmi2Status::fmi2OK);
                    assert_eq!(
                        fmi2SetReal(c2, vin.as_ptr(), vin.len(), u.as_ptr()),
                        fmi2Status::fmi2OK
                    );
                    assert_eq!(
                        fmi2GetContinuousStates(c2, x.as_mut_ptr(), N),
                        fmi2Status::fmi2OK
                    );
                    assert_eq!(
                        fmi2GetDerivatives(c2, dx.as_mut_ptr(), N),
                        fmi2Status::fmi2OK
                    );
                    for i in 0..N {
                        x[i] += H * dx[i];
                    }
                    assert_eq!(
                        fmi2SetContinuousStates(c2, x.as_ptr(), N),
                        fmi2Status::fmi2OK
                    );
                    assert_eq!(
                        fmi2CompletedIntegratorStep(c2, fmi2True, &mut enter, &mut stop),
                        fmi2Status::fmi2OK
                    );
                    assert_eq!(
                        fmi2GetReal(c2, outputs.as_ptr(), outputs.len(), y.as_mut_ptr()),
                        fmi2Status::fmi2OK
                    );
                    assert_eq!(fmi3SetTime(c3, t), fmi3Status::fmi3OK);
                    assert_eq!(
                        fmi3SetFloat64(c3, vin.as_ptr(), vin.len(), u.as_ptr(), u.len()),
                        fmi3Status::fmi3OK
                    );
                    assert_eq!(
                        fmi3GetContinuousStates(c3, x.as_mut_ptr(), N),
                        fmi3Status::fmi3OK
                    );
                    assert_eq!(
                        fmi3GetContinuousStateDerivatives(c3, dx.as_mut_ptr(), N),
                        fmi3Status::fmi3OK
                    );
                    for i in 0..N {
                        x[i] += H * dx[i];
                    }
                    assert_eq!(
                        fmi3SetContinuousStates(c3, x.as_ptr(), N),
                        fmi3Status::fmi3OK
                    );
                    assert_eq!(
                        fmi3CompletedIntegratorStep(c3, 1, &mut enter3, &mut stop3),
                        fmi3Status::fmi3OK
                    );
                    assert_eq!(
                        fmi3GetFloat64(
                            c3,
                            outputs.as_ptr(),
                            outputs.len(),
                            y.as_mut_ptr(),
                            y.len()
                        ),
                        fmi3Status::fmi3OK
                    );
                }
            }
        });
        assert_eq!(n, 0, "Model Exchange, mode {mode}: {n} allocations");
        assert!(
            y.iter().all(|v| v.is_finite()) && x[2] != 0.0,
            "the plant moved: {x:?}"
        );
        // SAFETY: live instances, freed once.
        unsafe {
            fmi2FreeInstance(c2);
            fmi3FreeInstance(c3);
        }
    }
}
