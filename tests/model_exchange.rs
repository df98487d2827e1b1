//! The plant as a Model Exchange FMU (FMI 2.0 chapter 3) through the exported C API: the
//! lifecycle of Event and Continuous-Time Mode, the states and derivatives a master's integrator
//! sees, what is refused, and the derivatives integrated by classical RK4 here reproducing the
//! co-simulation step bit for bit (no hidden integrator: the derivatives are the plant's).

mod common;

use common::*;
use quadrotor_fmu::models::{Controller, Plant};

const N: usize = 16;

/// A Model Exchange instance of the plant, logging on.
fn me_plant() -> Fmu {
    let (c, log, callbacks) = instantiate_raw(Plant::GUID, fmi2ModelExchange, true);
    assert!(!c.is_null(), "{:?}", log.take());
    log.take();
    Fmu {
        c,
        log,
        callbacks,
        t: 0.0,
    }
}

/// Through initialization into Event Mode (`set` applied in Initialization Mode), then into
/// Continuous-Time Mode.
fn to_continuous_time(f: &Fmu, set: &[(&str, f64)]) {
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(f.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            OK
        );
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        for (name, v) in set {
            assert_eq!(f.set_real(vr::<Plant>(name), *v), OK, "{name}");
        }
        assert_eq!(fmi2ExitInitializationMode(f.c), OK);
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: fmi2True,
            terminateSimulation: fmi2True,
            nominalsOfContinuousStatesChanged: fmi2True,
            valuesOfContinuousStatesChanged: fmi2True,
            nextEventTimeDefined: fmi2True,
            nextEventTime: 1.0,
        };
        assert_eq!(fmi2NewDiscreteStates(f.c, &mut info), OK);
        assert_eq!(info, fmi2EventInfo::default(), "nothing discrete happens");
        assert_eq!(fmi2EnterContinuousTimeMode(f.c), OK);
    }
}

fn states(f: &Fmu) -> [f64; N] {
    let mut x = [f64::NAN; N];
    assert_eq!(
        unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), N) },
        OK
    );
    x
}

fn derivatives(f: &Fmu) -> [f64; N] {
    let mut dx = [f64::NAN; N];
    assert_eq!(unsafe { fmi2GetDerivatives(f.c, dx.as_mut_ptr(), N) }, OK);
    dx
}

fn set_states(f: &Fmu, x: &[f64; N]) -> fmi2Status {
    unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), N) }
}

/// The state vector is the outputs (x … psi_dot, rotor_1 … rotor_4) in the order the XML's
/// `<Derivatives>` lists them; at the initial hover the derivatives are zero; a thrust step
/// gives the vertical acceleration `(f − m g)/m` (hand arithmetic: m = 2 kg, f = 2·9.81·1.1,
/// so ż̇ = 0.981 m/s²) and nothing else moves.
#[test]
fn states_are_the_outputs_and_derivatives_follow_the_inputs() {
    let f = me_plant();
    to_continuous_time(&f, &[("init.z", 1.5), ("init.vx", 0.25)]);
    let x = states(&f);
    let names = [
        "x",
        "y",
        "z",
        "phi",
        "theta",
        "psi",
        "vx",
        "vy",
        "vz",
        "phi_dot",
        "theta_dot",
        "psi_dot",
        "rotor_1",
        "rotor_2",
        "rotor_3",
        "rotor_4",
    ];
    for (i, n) in names.iter().enumerate() {
        assert_eq!(x[i], f.real(vr::<Plant>(n)), "{n}");
        assert_eq!(
            derivatives(&f)[i],
            f.real(vr::<Plant>(&format!("der({n})"))),
            "der({n}) by fmi2GetReal"
        );
    }
    assert_eq!((x[2], x[6]), (1.5, 0.25));
    let dx = derivatives(&f);
    assert_eq!(dx[0], 0.25, "dx/dt = vx");
    // Drag: v̇x = −k1/m·vx (k1 = 0.012 N·s/m, m = 2 kg: −0.0015 m/s²).
    let k1 = f.real(vr::<Plant>("k1"));
    assert_eq!(dx[6], -k1 / 2.0 * 0.25);
    let moved = |dx: &[f64; N]| (0..N).filter(|&i| dx[i] != 0.0).collect::<Vec<usize>>();
    assert_eq!(moved(&dx), [0, 6]);
    assert_eq!(f.set_real(vr::<Plant>("thrust"), 2.0 * 9.81 * 1.1), OK);
    let dx = derivatives(&f);
    assert!((dx[8] - 0.981).abs() < 1e-12, "{}", dx[8]);
    assert_eq!(moved(&dx), [0, 6, 8]);
}

/// Classical RK4 at 1 ms over 0.5 s on `fmi2SetContinuousStates` / `fmi2GetDerivatives`,
/// arithmetic written as `quadcore::Plant::step` writes it, lands on the co-simulation plant's
/// state bit for bit, with a thrust and a torque step so every body state moves.
#[test]
fn rk4_on_the_derivatives_is_the_co_simulation_step_bit_for_bit() {
    let inputs = [
        ("thrust", 2.0 * 9.81 * 1.05),
        ("tau_x", 1.0),
        ("tau_z", -0.4),
    ];
    let me = me_plant();
    to_continuous_time(&me, &[]);
    let mut cs = Fmu::initialized::<Plant>();
    for (name, v) in inputs {
        assert_eq!(me.set_real(vr::<Plant>(name), v), OK);
        assert_eq!(cs.set_real(vr::<Plant>(name), v), OK);
    }
    let dt = 1e-3;
    let mut x = states(&me);
    for k in 0..500 {
        let stage = |s: &[f64; N]| {
            assert_eq!(set_states(&me, s), OK);
            derivatives(&me)
        };
        let k1 = stage(&x);
        let k2 = stage(&std::array::from_fn(|i| x[i] + k1[i] * (0.5 * dt)));
        let k3 = stage(&std::array::from_fn(|i| x[i] + k2[i] * (0.5 * dt)));
        let k4 = stage(&std::array::from_fn(|i| x[i] + k3[i] * dt));
        for i in 0..N {
            x[i] += (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * (dt / 6.0);
        }
        unsafe {
            assert_eq!(fmi2SetTime(me.c, (k + 1) as f64 * dt), OK);
        }
        assert_eq!(cs.step(dt), OK);
    }
    assert_eq!(set_states(&me, &x), OK);
    let names = [
        "x", "y", "z", "phi", "theta", "psi", "vz", "phi_dot", "psi_dot",
    ];
    for n in names {
        let v = vr::<Plant>(n);
        assert_eq!(me.real(v).to_bits(), cs.real(v).to_bits(), "{n}");
    }
    let (z, phi) = (cs.real(vr::<Plant>("z")), cs.real(vr::<Plant>("phi")));
    assert!(
        z > 0.05 && phi > 0.05,
        "z = {z}, phi = {phi}: the plant moves"
    );
}

/// The mode functions only where FMI 2.0's table allows them; a co-simulation call on a Model
/// Exchange instance, and a Model Exchange one on a co-simulation instance, is an illegal
/// sequence.
#[test]
fn illegal_sequences_are_refused() {
    let f = me_plant();
    let mut x = [0.0; N];
    unsafe {
        assert_eq!(
            fmi2GetDerivatives(f.c, x.as_mut_ptr(), N),
            ERROR,
            "instantiated"
        );
    }
    let f = me_plant();
    to_continuous_time(&f, &[]);
    unsafe {
        assert_eq!(
            fmi2DoStep(f.c, 0.0, 1e-3, fmi2True),
            ERROR,
            "no fmi2DoStep in ME"
        );
    }
    let f = me_plant();
    to_continuous_time(&f, &[]);
    unsafe {
        assert_eq!(fmi2EnterEventMode(f.c), OK);
        assert_eq!(
            fmi2SetContinuousStates(f.c, x.as_ptr(), N),
            ERROR,
            "event mode"
        );
    }
    let cs = Fmu::initialized::<Plant>();
    unsafe {
        assert_eq!(fmi2EnterEventMode(cs.c), ERROR, "co-simulation instance");
    }
    let cs = Fmu::initialized::<Plant>();
    unsafe {
        assert_eq!(fmi2GetContinuousStates(cs.c, x.as_mut_ptr(), N), ERROR);
    }
}

/// Wrong lengths, NULL arrays and non-finite states are refused by name, the states as they
/// were; a tunable parameter may be set in Event Mode, not in Continuous-Time Mode.
#[test]
fn bad_arguments_are_refused() {
    let f = me_plant();
    to_continuous_time(&f, &[]);
    let before = states(&f);
    let mut x = before;
    unsafe {
        assert_eq!(fmi2GetDerivatives(f.c, x.as_mut_ptr(), N - 1), ERROR);
    }
    assert!(f
        .logs()
        .iter()
        .any(|r| r.message.contains("15 values for 16")));
    let f = me_plant();
    to_continuous_time(&f, &[]);
    unsafe {
        assert_eq!(fmi2GetContinuousStates(f.c, std::ptr::null_mut(), N), ERROR);
    }
    let f = me_plant();
    to_continuous_time(&f, &[]);
    x[4] = f64::NAN;
    assert_eq!(set_states(&f, &x), ERROR);
    assert!(f
        .logs()
        .iter()
        .any(|r| r.message.contains("state theta = NaN is not finite")));
    let f = me_plant();
    to_continuous_time(&f, &[]);
    assert_eq!(
        f.set_real(vr::<Plant>("m"), 2.5),
        ERROR,
        "continuous-time mode"
    );
    let f = me_plant();
    to_continuous_time(&f, &[]);
    unsafe {
        assert_eq!(fmi2EnterEventMode(f.c), OK);
    }
    assert_eq!(f.set_real(vr::<Plant>("m"), 2.5), OK, "event mode");
    // Before the states are first set, as before a co-simulation plant's first step, the
    // initial state follows the parameters: the rotors start at the new hover speed.
    let after = states(&f);
    assert_eq!(after[..12], before[..12]);
    assert_eq!(after[12], (2.5 * 9.81 / (4.0 * 8e-6f64)).sqrt());
    let mut none = [0.0; 0];
    unsafe {
        assert_eq!(fmi2GetEventIndicators(f.c, none.as_mut_ptr(), 0), OK);
        assert_eq!(fmi2GetEventIndicators(f.c, x.as_mut_ptr(), 1), ERROR);
    }
}

/// The nominal values: 1 for the body states, the default vehicle's hover speed for the rotors
/// (√(m g / (4 C_T)) = √(2·9.81/(4·8e-6)) ≈ 783.0 rad/s), already before initialization.
#[test]
fn nominals() {
    let f = me_plant();
    let mut n = [0.0; N];
    unsafe {
        assert_eq!(
            fmi2GetNominalsOfContinuousStates(f.c, n.as_mut_ptr(), N),
            OK
        );
    }
    let hover = (2.0 * 9.81 / (4.0 * 8e-6f64)).sqrt();
    assert!(n[..12].iter().all(|&v| v == 1.0));
    assert!(n[12..].iter().all(|&v| v == hover), "{n:?}");
    // FMI 2.0's XML declares the same (FMI's default 1 left out), for masters that read it
    // there; FMI 3.0's does not (rust-fmi 0.8 refuses the attribute on a Float64).
    let xml = quadrotor_fmu::fmi::xml::model_description::<Plant>().unwrap();
    assert_eq!(xml.matches(&format!(r#"nominal="{hover}""#)).count(), 4);
    assert_eq!(xml.matches("nominal=").count(), 4);
    let xml3 = quadrotor_fmu::fmi::xml3::model_description3::<Plant>().unwrap();
    assert_eq!(xml3.matches("nominal=").count(), 0);
}

/// An FMU state taken in Continuous-Time Mode restores the states; a model without continuous
/// states cannot be instantiated for Model Exchange.
#[test]
fn fmu_state_round_trip_and_refusal() {
    let f = me_plant();
    to_continuous_time(&f, &[]);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let saved = states(&f);
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK);
    }
    let mut x = saved;
    x[2] = 3.0;
    assert_eq!(set_states(&f, &x), OK);
    assert_eq!(f.real(vr::<Plant>("z")), 3.0);
    unsafe {
        assert_eq!(fmi2SetFMUstate(f.c, s), OK);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK);
    }
    assert_eq!(states(&f), saved);
    let (c, log, _cb) = instantiate_raw(Controller::GUID, fmi2ModelExchange, true);
    assert!(c.is_null());
    assert!(log
        .take()
        .iter()
        .any(|r| r.message.contains("no continuous states")));
}

/// A Model Exchange instance of the plant through `fmi3InstantiateModelExchange`, logging off.
fn me3_plant() -> quadrotor_fmu::fmi::types3::fmi3Instance {
    let token = std::ffi::CString::new(Plant::GUID).unwrap();
    let c = unsafe {
        quadrotor_fmu::c_api3::fmi3InstantiateModelExchange(
            c"me3".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            std::ptr::null_mut(),
            None,
        )
    };
    assert!(!c.is_null());
    c
}

/// FMI 3.0's Model Exchange on the same instance type: through `fmi3InstantiateModelExchange`
/// and Event Mode into Continuous-Time Mode, 16 states, no event indicators, nothing discrete;
/// the same RK4 as above on `fmi3SetContinuousStates` / `fmi3GetContinuousStateDerivatives`
/// lands on FMI 2.0's Model Exchange states bit for bit.
#[test]
fn fmi3_model_exchange_equals_fmi2() {
    use quadrotor_fmu::c_api3::*;
    use quadrotor_fmu::fmi::types3::fmi3Status;
    const OK3: fmi3Status = fmi3Status::fmi3OK;
    let c = me3_plant();
    let thrust = vr::<Plant>("thrust");
    let tau_y = vr::<Plant>("tau_y");
    let (mut n, mut ni) = (0usize, 7usize);
    let mut flags = [true; 5];
    let mut next = 1.0;
    unsafe {
        assert_eq!(fmi3GetNumberOfContinuousStates(c, &mut n), OK3);
        assert_eq!(fmi3GetNumberOfEventIndicators(c, &mut ni), OK3);
        assert_eq!((n, ni), (N, 0));
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK3);
        assert_eq!(fmi3ExitInitializationMode(c), OK3);
        let [a, b, d, e, g] = &mut flags;
        assert_eq!(fmi3UpdateDiscreteStates(c, a, b, d, e, g, &mut next), OK3);
        assert_eq!((flags, next), ([false; 5], 0.0));
        assert_eq!(fmi3EnterContinuousTimeMode(c), OK3);
        assert_eq!(fmi3SetFloat64(c, &thrust, 1, &21.0, 1), OK3);
        assert_eq!(fmi3SetFloat64(c, &tau_y, 1, &0.3, 1), OK3);
    }
    let me2 = me_plant();
    to_continuous_time(&me2, &[]);
    assert_eq!(me2.set_real(thrust, 21.0), OK);
    assert_eq!(me2.set_real(tau_y, 0.3), OK);
    let dt = 1e-3;
    let (mut x3, mut x2) = ([0.0; N], states(&me2));
    unsafe {
        assert_eq!(fmi3GetContinuousStates(c, x3.as_mut_ptr(), N), OK3);
    }
    let rk4 = |x: &mut [f64; N], f: &mut dyn FnMut(&[f64; N]) -> [f64; N]| {
        let k1 = f(x);
        let k2 = f(&std::array::from_fn(|i| x[i] + k1[i] * (0.5 * dt)));
        let k3 = f(&std::array::from_fn(|i| x[i] + k2[i] * (0.5 * dt)));
        let k4 = f(&std::array::from_fn(|i| x[i] + k3[i] * dt));
        for i in 0..N {
            x[i] += (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * (dt / 6.0);
        }
    };
    for _ in 0..300 {
        rk4(&mut x3, &mut |s| {
            let mut dx = [f64::NAN; N];
            unsafe {
                assert_eq!(fmi3SetContinuousStates(c, s.as_ptr(), N), OK3);
                assert_eq!(
                    fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), N),
                    OK3
                );
            }
            dx
        });
        rk4(&mut x2, &mut |s| {
            assert_eq!(set_states(&me2, s), OK);
            derivatives(&me2)
        });
        let (mut enter, mut stop) = (true, true);
        unsafe {
            assert_eq!(
                fmi3CompletedIntegratorStep(c, 1, &mut enter, &mut stop),
                OK3
            );
        }
        assert!(!enter && !stop);
    }
    assert_eq!(x3.map(f64::to_bits), x2.map(f64::to_bits));
    assert!(x3[4] > 0.01 && x3[0] > 5e-4, "theta and x move: {x3:?}");
    unsafe {
        assert_eq!(
            fmi3DoStep(c, 0.0, dt, 0, &mut false, &mut false, &mut false, &mut 0.0),
            fmi3Status::fmi3Error
        );
        fmi3FreeInstance(c);
    }
}

/// Fuzzer finding 8: an FMU state deserialized from a forged buffer (the checksum recomputed)
/// put NaN into a state, and `fmi2GetContinuousStates` handed it out with `fmi2OK`. The states
/// are now checked like every value read: `fmi2Error`, naming the state.
#[test]
fn a_forged_fmu_state_with_a_nan_state_is_not_handed_out() {
    use quadrotor_fmu::fmi::model::schema_hash;
    use quadrotor_fmu::fmi::serial;
    let f = me_plant();
    to_continuous_time(&f, &[]);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK);
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), OK);
    }
    let mut bytes = vec![0u8; size];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr().cast(), size),
            OK
        );
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK);
    }
    let hash = schema_hash::<Plant>();
    let mut payload = serial::decode(Plant::GUID, hash, &bytes).unwrap().to_vec();
    // The hover speed is in the state (rotor_1 … rotor_4), then in the four rotor commands: the
    // fourth occurrence is rotor_4.
    let hover = states(&f)[15].to_le_bytes();
    let at: Vec<usize> = (0..payload.len() - 7)
        .filter(|&i| payload[i..i + 8] == hover)
        .collect();
    assert!(at.len() >= 4, "{at:?}");
    payload[at[3]..at[3] + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    let forged = serial::encode(Plant::GUID, hash, &payload);
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(f.c, forged.as_ptr().cast(), forged.len(), &mut s),
            OK
        );
        assert_eq!(fmi2SetFMUstate(f.c, s), OK);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK);
    }
    let mut x = [0.0; N];
    unsafe {
        assert_eq!(fmi2GetContinuousStates(f.c, x.as_mut_ptr(), N), ERROR);
    }
    assert!(f
        .logs()
        .iter()
        .any(|r| r.message.contains("state rotor_4 = NaN is not finite")));
}

/// Restoring from `error` brings back the lifecycle state the FMU state was taken in, unless an
/// instance of the other interface could not be in it: a co-simulation state (`stepComplete`)
/// set into a Model Exchange instance in `error` is refused, and the instance stays in `error`.
#[test]
fn a_co_simulation_state_cannot_revive_a_model_exchange_instance() {
    let cs = Fmu::initialized::<Plant>();
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(cs.c, &mut s), OK);
    }
    let me = me_plant();
    to_continuous_time(&me, &[]);
    unsafe {
        assert_eq!(fmi2DoStep(me.c, 0.0, 1e-3, fmi2True), ERROR, "now in error");
        assert_eq!(fmi2SetFMUstate(me.c, s), ERROR);
        assert_eq!(fmi2FreeFMUstate(cs.c, &mut s), OK);
        assert_eq!(fmi2EnterEventMode(me.c), ERROR, "still in error");
    }
    assert!(me.logs().iter().any(|r| r
        .message
        .contains("which an instance made for Model Exchange cannot enter")));
}

/// A call with a NULL out-argument writes none of the others: `fmi2CompletedIntegratorStep`
/// and its `fmi3` namesake, and `fmi3UpdateDiscreteStates`, refuse naming the NULL one and
/// leave every other out-argument as the master left it.
#[test]
fn a_null_out_argument_leaves_the_others_unwritten() {
    use quadrotor_fmu::c_api3::*;
    use quadrotor_fmu::fmi::types3::fmi3Status;
    let null2 = std::ptr::null_mut::<fmi2Boolean>();
    let f = me_plant();
    to_continuous_time(&f, &[]);
    let mut enter: fmi2Boolean = 7;
    unsafe {
        assert_eq!(
            fmi2CompletedIntegratorStep(f.c, fmi2True, &mut enter, null2),
            ERROR
        );
    }
    assert_eq!(enter, 7, "enterEventMode written though the call failed");
    assert!(f
        .logs()
        .iter()
        .any(|r| r.message.contains("argument terminateSimulation is NULL")));

    let me3 = || unsafe {
        let c = me3_plant();
        assert_eq!(
            fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
            fmi3Status::fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), fmi3Status::fmi3OK);
        c
    };
    let c = me3();
    let mut flags = [true; 5];
    unsafe {
        let [a, b, d, e, g] = &mut flags;
        assert_eq!(
            fmi3UpdateDiscreteStates(c, a, b, d, e, g, std::ptr::null_mut()),
            fmi3Status::fmi3Error
        );
        fmi3FreeInstance(c);
    }
    assert_eq!(flags, [true; 5], "flags written though the call failed");
    let c = me3();
    let mut stop = true;
    unsafe {
        assert_eq!(fmi3EnterContinuousTimeMode(c), fmi3Status::fmi3OK);
        assert_eq!(
            fmi3CompletedIntegratorStep(c, 1, std::ptr::null_mut(), &mut stop),
            fmi3Status::fmi3Error
        );
        fmi3FreeInstance(c);
    }
    assert!(stop, "terminateSimulation written though the call failed");
}
