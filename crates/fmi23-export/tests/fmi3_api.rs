//! The FMI 3.0 co-simulation C API in process: lifecycle, the time variable, the typed access,
//! FMU state, refused interfaces and illegal call sequences, and the FMI 3.0 logger; and the
//! same trajectory as through FMI 2.0, bit for bit.

mod common;
use common::*;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

use self::c_api3::*;
use fmi23_export::test_models::Echo;
use fmi23_export::types3::*;
use fmi23_export::xml3::time_value_reference;

const OK3: fmi3Status = fmi3Status::fmi3OK;
const ERR3: fmi3Status = fmi3Status::fmi3Error;

/// The messages an FMI 3.0 instance logged: (status, category, message).
type Log3 = Mutex<Vec<(fmi3Status, String, String)>>;

unsafe extern "C" fn log3(env: *mut c_void, s: fmi3Status, cat: *const c_char, msg: *const c_char) {
    // SAFETY: `env` is the `Log3` the test passed as instanceEnvironment; both strings are the
    // FMU's NUL-terminated ones.
    unsafe {
        let log = &*(env as *const Log3);
        let cat = CStr::from_ptr(cat).to_string_lossy().into_owned();
        let msg = CStr::from_ptr(msg).to_string_lossy().into_owned();
        log.lock().unwrap().push((s, cat, msg));
    }
}

struct Fmu3 {
    c: fmi3Instance,
    log: Box<Log3>,
}

impl Fmu3 {
    fn try_new(guid: &str, event_mode: bool, logger: bool) -> (fmi3Instance, Box<Log3>) {
        let log: Box<Log3> = Box::default();
        let name = CString::new("inst3").unwrap();
        let token = CString::new(guid).unwrap();
        let env = &*log as *const Log3 as *mut c_void;
        let cb: fmi3LogMessageCallback = if logger { Some(log3) } else { None };
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                core::ptr::null(),
                0,
                1,
                u8::from(event_mode),
                0,
                core::ptr::null(),
                0,
                env,
                cb,
                None,
            )
        };
        (c, log)
    }

    fn new<M: Model>() -> Self {
        let (c, log) = Self::try_new(M::GUID, false, true);
        assert!(!c.is_null(), "{:?}", log.lock().unwrap());
        Fmu3 { c, log }
    }

    fn messages(&self) -> String {
        let log = self.log.lock().unwrap();
        log.iter()
            .map(|(_, _, m)| m.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    }

    fn init(&mut self) {
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(self.c, 0, 0.0, 0.0, 0, 0.0),
                OK3
            );
            assert_eq!(fmi3ExitInitializationMode(self.c), OK3);
        }
    }

    fn float64(&self, vr: u32) -> (fmi3Status, f64) {
        let mut v = f64::NAN;
        let s = unsafe { fmi3GetFloat64(self.c, &vr, 1, &mut v, 1) };
        (s, v)
    }

    fn set_float64(&self, vr: u32, v: f64) -> fmi3Status {
        unsafe { fmi3SetFloat64(self.c, &vr, 1, &v, 1) }
    }

    /// One step of `h` from `t`; the four outputs of fmi3DoStep.
    fn step(&self, t: f64, h: f64) -> (fmi3Status, [bool; 3], f64) {
        let (mut e, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        let s = unsafe { fmi3DoStep(self.c, t, h, 0, &mut e, &mut term, &mut early, &mut last) };
        (s, [e, term, early], last)
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

#[test]
fn version_and_every_function_exists() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi3GetVersion()).to_str().unwrap(), "3.0");
    }
}

#[test]
fn lifecycle_time_and_step_outputs() {
    let mut f = Fmu3::new::<Integrator>();
    let time = time_value_reference::<Integrator>();
    assert_eq!(
        time, 11,
        "Integrator's table has 11 variables, time comes next"
    );
    assert_eq!(f.set_float64(Integrator::VR_K, 3.0), OK3);
    unsafe {
        // fmi3EnterInitializationMode carries fmi2SetupExperiment's startTime.
        assert_eq!(fmi3EnterInitializationMode(f.c, 1, 1e-6, 0.5, 1, 2.0), OK3);
        assert_eq!(fmi3ExitInitializationMode(f.c), OK3);
    }
    assert_eq!(f.float64(time), (OK3, 0.5));
    assert_eq!(f.float64(Integrator::VR_TWO_K), (OK3, 6.0));
    let mut t = 0.5;
    for _ in 0..10 {
        let (s, flags, last) = f.step(t, H);
        t += H;
        assert_eq!(s, OK3);
        assert_eq!(
            flags,
            [false, false, false],
            "no events, no termination, no early return"
        );
        assert_eq!(last, t);
    }
    // time among other value references, in one call.
    let vrs = [Integrator::VR_U, time, Integrator::VR_TWO_K];
    let mut out = [0.0; 3];
    unsafe {
        assert_eq!(
            fmi3GetFloat64(f.c, vrs.as_ptr(), 3, out.as_mut_ptr(), 3),
            OK3
        )
    };
    assert_eq!(out, [1.0, t, 6.0]);
    let mut steps = 0;
    unsafe {
        assert_eq!(
            fmi3GetInt32(f.c, &Integrator::VR_STEPS, 1, &mut steps, 1),
            OK3
        );
        assert_eq!(steps, 10);
        assert_eq!(fmi3Terminate(f.c), OK3);
        assert_eq!(fmi3Reset(f.c), OK3);
    }
    f.init();
    assert_eq!(f.float64(time), (OK3, 0.0));
    assert_eq!(
        f.float64(Integrator::VR_TWO_K),
        (OK3, 4.0),
        "reset restores the defaults"
    );
}

#[test]
fn time_cannot_be_set_and_values_must_be_scalars() {
    let mut f = Fmu3::new::<Integrator>();
    f.init();
    let time = time_value_reference::<Integrator>();
    assert_eq!(f.set_float64(time, 3.0), ERR3);
    assert!(
        f.messages().contains("independent variable time"),
        "{}",
        f.messages()
    );
    let mut f = Fmu3::new::<Integrator>();
    f.init();
    let mut out = [0.0; 2];
    unsafe {
        assert_eq!(
            fmi3GetFloat64(f.c, &Integrator::VR_U, 1, out.as_mut_ptr(), 2),
            ERR3
        );
    }
    assert!(
        f.messages().contains("every variable is a scalar"),
        "{}",
        f.messages()
    );
}

#[test]
fn booleans_are_c_bools_read_as_bytes() {
    let mut f = Fmu3::new::<Echo>();
    f.init();
    let (flag, flag_out) = (
        2u32,
        Echo::variables()[..]
            .iter()
            .position(|v| v.name == "flag_out"),
    );
    let flag_out = flag_out.unwrap() as u32;
    // Any non-zero byte is true (a C bool from a careless caller), and the output is a real bool.
    let mut t = 0.0;
    for (byte, want) in [(1u8, true), (0, false), (0x80, true)] {
        unsafe {
            assert_eq!(
                fmi3SetBoolean(f.c, &flag, 1, &byte, 1),
                OK3,
                "{}",
                f.messages()
            );
        }
        let (s, flags, _) = f.step(t, H);
        t += H;
        assert_eq!((s, flags), (OK3, [false; 3]));
        let mut out = !want;
        unsafe { assert_eq!(fmi3GetBoolean(f.c, &flag_out, 1, &mut out, 1), OK3) };
        assert_eq!(out, want, "byte {byte:#x}");
    }
}

#[test]
fn types_no_model_has_are_refused_and_empty_calls_pass() {
    let mut f = Fmu3::new::<Integrator>();
    f.init();
    let mut x = 0.0f32;
    let mut s: fmi3String = core::ptr::null();
    unsafe {
        assert_eq!(fmi3GetFloat32(f.c, &Integrator::VR_U, 1, &mut x, 1), ERR3);
        assert!(f.messages().contains("not Float32"), "{}", f.messages());
        let mut g = Fmu3::new::<Integrator>();
        g.init();
        assert_eq!(fmi3GetString(g.c, core::ptr::null(), 0, &mut s, 0), OK3);
        assert_eq!(fmi3GetUInt64(g.c, &99, 1, &mut 0u64, 1), ERR3);
        assert!(g.messages().contains("99"), "{}", g.messages());
    }
}

#[test]
fn fmu_state_round_trip_and_serialization() {
    let mut f = Fmu3::new::<Integrator>();
    f.init();
    let mut t = 0.0;
    for _ in 0..5 {
        assert_eq!(f.step(t, H).0, OK3);
        t += H;
    }
    let mut state: fmi3FMUState = core::ptr::null_mut();
    let mut size = 0usize;
    unsafe {
        assert_eq!(fmi3GetFMUState(f.c, &mut state), OK3);
        assert_eq!(fmi3SerializedFMUStateSize(f.c, state, &mut size), OK3);
    }
    let mut bytes = vec![0u8; size];
    unsafe {
        assert_eq!(
            fmi3SerializeFMUState(f.c, state, bytes.as_mut_ptr(), size),
            OK3
        )
    };
    let run = |f: &Fmu3, mut t: f64| -> Vec<u64> {
        (0..20)
            .map(|_| {
                assert_eq!(f.step(t, H).0, OK3, "{}", f.messages());
                t += H;
                f.float64(Integrator::VR_Y).1.to_bits()
            })
            .collect()
    };
    let first = run(&f, t);
    unsafe { assert_eq!(fmi3SetFMUState(f.c, state), OK3) };
    assert_eq!(
        run(&f, t),
        first,
        "restored state repeats the rest bit for bit"
    );
    // Restoring keeps the lifecycle state: the other instance is initialized first.
    let mut g = Fmu3::new::<Integrator>();
    g.init();
    let mut restored: fmi3FMUState = core::ptr::null_mut();
    unsafe {
        let s = fmi3DeserializeFMUState(g.c, bytes.as_ptr(), size, &mut restored);
        assert_eq!(s, OK3, "{}", g.messages());
        assert_eq!(fmi3SetFMUState(g.c, restored), OK3, "{}", g.messages());
    }
    assert_eq!(
        run(&g, t),
        first,
        "a deserialized state in another instance, too"
    );
    unsafe {
        assert_eq!(fmi3FreeFMUState(f.c, &mut state), OK3);
        assert_eq!(fmi3FreeFMUState(g.c, &mut restored), OK3);
        assert!(state.is_null() && restored.is_null());
    }
}

#[test]
fn the_fmi3_trajectory_is_the_fmi2_one_bit_for_bit() {
    let mut f2 = Fmu::new::<Integrator>();
    f2.init();
    let mut f3 = Fmu3::new::<Integrator>();
    f3.init();
    let mut t = 0.0;
    for k in 0..200 {
        let u = (k as f64 * 0.37).sin();
        assert_eq!(f2.set_real(Integrator::VR_U, u), OK);
        assert_eq!(f3.set_float64(Integrator::VR_U, u), OK3);
        assert_eq!(f2.step(H), OK);
        assert_eq!(f3.step(t, H).0, OK3);
        t += H;
        for vr in [Integrator::VR_Y, Integrator::VR_KY] {
            assert_eq!(
                f2.real(vr).to_bits(),
                f3.float64(vr).1.to_bits(),
                "step {k}, vr {vr}"
            );
        }
    }
}

#[test]
fn instantiation_refusals() {
    // Event Mode asked for: refused, logged, NULL.
    let (c, log) = Fmu3::try_new(Integrator::GUID, true, true);
    assert!(c.is_null());
    assert!(
        log.lock().unwrap()[0].2.contains("eventModeUsed"),
        "{:?}",
        log.lock().unwrap()
    );
    // An unknown token.
    let (c, log) = Fmu3::try_new("{not-a-guid}", false, true);
    assert!(c.is_null());
    assert!(log.lock().unwrap()[0].2.contains("no model with GUID"));
    // No logger at all is allowed in FMI 3.0, and logs nothing.
    let (c, _log) = Fmu3::try_new(Integrator::GUID, false, false);
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi3GetFloat32(c, &0, 1, &mut 0.0, 1), ERR3);
        fmi3FreeInstance(c);
    }
    // Model Exchange for a model without continuous states: NULL, with the reason logged.
    let log: Box<Log3> = Box::default();
    let env = &*log as *const Log3 as *mut c_void;
    let token = CString::new(Integrator::GUID).unwrap();
    let me = unsafe {
        fmi3InstantiateModelExchange(
            c"m".as_ptr(),
            token.as_ptr(),
            core::ptr::null(),
            0,
            0,
            env,
            Some(log3),
        )
    };
    assert!(me.is_null());
    assert!(log.lock().unwrap()[0]
        .2
        .contains("has no continuous states: co-simulation only"));
}

#[test]
fn functions_of_modes_a_co_simulation_instance_never_enters_are_illegal() {
    let mut f = Fmu3::new::<Integrator>();
    unsafe {
        assert_eq!(fmi3EnterEventMode(f.c), ERR3);
    }
    assert!(
        f.messages()
            .contains("fmi3EnterEventMode: illegal call sequence"),
        "{}",
        f.messages()
    );
    // The instance is now in `error`: Reset brings it back.
    unsafe {
        assert_eq!(fmi3Reset(f.c), OK3);
    }
    f.init();
    unsafe {
        assert_eq!(fmi3EnterStepMode(f.c), ERR3);
        assert_eq!(fmi3Reset(f.c), OK3);
    }
    f.init();
    unsafe {
        assert_eq!(fmi3SetTime(f.c, 1.0), ERR3);
    }
    assert!(f.messages().contains("fmi3SetTime: illegal call sequence"));
    // DoStep before initialization, ExitInitializationMode twice.
    let g = Fmu3::new::<Integrator>();
    assert_eq!(g.step(0.0, H).0, ERR3);
    assert!(
        g.messages().contains("fmi3DoStep: illegal call sequence"),
        "{}",
        g.messages()
    );
    // Event Mode and time are Model Exchange's only (a co-simulation instance never enters
    // its states); clocks and Configuration Mode nobody's.
    for state in fmi23_export::state::State::ALL {
        for f in [
            &fmi23_export::state::fmi3::ENTER_EVENT_MODE,
            &fmi23_export::state::fmi3::SET_TIME,
        ] {
            assert_eq!(
                f.allowed_in(state),
                state.model_exchange_only(),
                "{} in {state:?}",
                f.name
            );
        }
        for f in [
            &fmi23_export::state::fmi3::GET_CLOCK,
            &fmi23_export::state::fmi3::ENTER_CONFIGURATION_MODE,
        ] {
            assert!(!f.allowed_in(state), "{} in {state:?}", f.name);
        }
    }
}

#[test]
fn null_arguments_are_errors_not_crashes() {
    let mut f = Fmu3::new::<Integrator>();
    f.init();
    unsafe {
        assert_eq!(fmi3GetFloat64(f.c, core::ptr::null(), 1, &mut 0.0, 1), ERR3);
        let mut f = Fmu3::new::<Integrator>();
        f.init();
        let (mut a, mut b, mut c) = (false, false, false);
        assert_eq!(
            fmi3DoStep(
                f.c,
                0.0,
                H,
                0,
                &mut a,
                &mut b,
                &mut c,
                core::ptr::null_mut()
            ),
            ERR3
        );
        assert!(
            f.messages().contains("lastSuccessfulTime"),
            "{}",
            f.messages()
        );
        assert_eq!(
            fmi3GetFloat64(core::ptr::null_mut(), &0, 1, &mut 0.0, 1),
            ERR3
        );
        fmi3FreeInstance(core::ptr::null_mut());
    }
}

#[test]
fn a_step_whose_end_overflows_the_time_is_refused_in_both_apis() {
    // Found by the fuzzer: fmi3DoStep(1e300, f64::MAX) returned OK with lastSuccessfulTime = inf.
    let f = Fmu3::new::<Integrator>();
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(f.c, 0, 0.0, 1e300, 0, 0.0), OK3);
        assert_eq!(fmi3ExitInitializationMode(f.c), OK3);
    }
    let (s, _, _) = f.step(1e300, f64::MAX);
    assert_eq!(s, ERR3);
    assert!(
        f.messages().contains("ends past the largest finite time"),
        "{}",
        f.messages()
    );
    let f2 = Fmu::new::<Integrator>();
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(f2.c, fmi2False, 0.0, 1e300, fmi2False, 0.0),
            OK
        );
        assert_eq!(fmi2EnterInitializationMode(f2.c), OK);
        assert_eq!(fmi2ExitInitializationMode(f2.c), OK);
        assert_eq!(
            fmi2DoStep(f2.c, 1e300, f64::MAX, fmi2True),
            fmi2Status::fmi2Error
        );
    }
}
