//! Table-driven check of the FMI 2.0.4 co-simulation state table: every function called in a
//! state where the standard does not allow it returns fmi2Error and logs "illegal call sequence".
//! The allowed states are written out here independently of the implementation's masks.

mod common;
use common::*;

#[derive(Clone, Copy, Debug, PartialEq)]
enum S {
    Instantiated,
    Init,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}
use S::*;

/// Bring a fresh Integrator instance to `s`.
fn reach(s: S) -> Fmu {
    let mut f = Fmu::new::<Integrator>();
    unsafe {
        match s {
            Instantiated => {}
            Init => assert_eq!(fmi2EnterInitializationMode(f.c), OK),
            _ => f.init(),
        }
        match s {
            Terminated => assert_eq!(fmi2Terminate(f.c), OK),
            Error => assert_eq!(f.do_step(0.0, -1.0), ERROR),
            Fatal => {
                assert_eq!(f.set_boolean(Integrator::VR_PANIC, true), OK);
                assert_eq!(f.step(H), FATAL);
            }
            _ => {}
        }
    }
    f.logs();
    f
}

type Call = fn(&Fmu) -> fmi2Status;

const GET_LIKE: &[S] = &[Init, StepComplete, Terminated, Error];
const SET_LIKE: &[S] = &[Instantiated, Init, StepComplete];
const STATE_LIKE: &[S] = &[Instantiated, Init, StepComplete, Terminated, Error];
const STATUS_LIKE: &[S] = &[StepComplete, Terminated];

fn table() -> Vec<(&'static str, &'static [S], Call)> {
    vec![
        (
            "fmi2SetDebugLogging",
            &[Instantiated, Init, StepComplete, Terminated, Error],
            |f| unsafe { fmi2SetDebugLogging(f.c, fmi2True, 0, std::ptr::null()) },
        ),
        ("fmi2SetupExperiment", &[Instantiated], |f| unsafe {
            fmi2SetupExperiment(f.c, fmi2False, 0.0, 0.0, fmi2False, 0.0)
        }),
        ("fmi2EnterInitializationMode", &[Instantiated], |f| unsafe {
            fmi2EnterInitializationMode(f.c)
        }),
        ("fmi2ExitInitializationMode", &[Init], |f| unsafe {
            fmi2ExitInitializationMode(f.c)
        }),
        ("fmi2Terminate", &[StepComplete], |f| unsafe {
            fmi2Terminate(f.c)
        }),
        ("fmi2Reset", STATE_LIKE, |f| unsafe { fmi2Reset(f.c) }),
        ("fmi2GetReal", GET_LIKE, |f| f.get_real(Integrator::VR_Y).0),
        ("fmi2GetInteger", GET_LIKE, |f| {
            f.get_integer(Integrator::VR_STEPS).0
        }),
        ("fmi2GetBoolean", GET_LIKE, |f| {
            f.get_boolean(Integrator::VR_PANIC).0
        }),
        ("fmi2GetString", GET_LIKE, |f| unsafe {
            fmi2GetString(f.c, std::ptr::null(), 0, std::ptr::null_mut())
        }),
        ("fmi2SetReal", SET_LIKE, |f| {
            f.set_real(Integrator::VR_U, 1.0)
        }),
        ("fmi2SetInteger", SET_LIKE, |f| unsafe {
            fmi2SetInteger(f.c, std::ptr::null(), 0, std::ptr::null())
        }),
        ("fmi2SetBoolean", SET_LIKE, |f| {
            f.set_boolean(Integrator::VR_NAN, false)
        }),
        ("fmi2SetString", SET_LIKE, |f| unsafe {
            fmi2SetString(f.c, std::ptr::null(), 0, std::ptr::null())
        }),
        ("fmi2GetFMUstate", STATE_LIKE, |f| unsafe {
            let mut s = std::ptr::null_mut();
            let r = fmi2GetFMUstate(f.c, &mut s);
            if r == OK {
                assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK);
            }
            r
        }),
        ("fmi2FreeFMUstate", STATE_LIKE, |f| unsafe {
            fmi2FreeFMUstate(f.c, std::ptr::null_mut())
        }),
        ("fmi2GetDirectionalDerivative", GET_LIKE, |f| unsafe {
            fmi2GetDirectionalDerivative(
                f.c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut(),
            )
        }),
        ("fmi2DoStep", &[StepComplete], |f| f.do_step(0.0, H)),
        ("fmi2CancelStep", &[], |f| unsafe { fmi2CancelStep(f.c) }),
        ("fmi2GetStatus", STATUS_LIKE, |f| unsafe {
            let mut s = OK;
            fmi2GetStatus(f.c, fmi2DoStepStatus, &mut s)
        }),
        ("fmi2GetRealStatus", STATUS_LIKE, |f| unsafe {
            let mut v = 0.0;
            fmi2GetRealStatus(f.c, fmi2LastSuccessfulTime, &mut v)
        }),
        ("fmi2GetBooleanStatus", STATUS_LIKE, |f| unsafe {
            let mut v = 0;
            fmi2GetBooleanStatus(f.c, fmi2Terminated, &mut v)
        }),
    ]
}

#[test]
fn illegal_call_sequences_are_errors() {
    let mut checked = 0;
    for (name, allowed, call) in table() {
        for s in [Instantiated, Init, StepComplete, Terminated, Error, Fatal] {
            let f = reach(s);
            let status = call(&f);
            if allowed.contains(&s) {
                let logs = f.logs();
                let refused = logs
                    .iter()
                    .any(|r| r.message.contains("illegal call sequence"));
                assert!(
                    !refused,
                    "{name} in {s:?} should be allowed: {status:?} {logs:?}"
                );
                continue;
            }
            assert_eq!(status, ERROR, "{name} in {s:?}");
            let r = f.assert_logged("illegal call sequence");
            assert!(r.message.starts_with(name), "{r:?}");
            assert_eq!(r.category, "logStatusError");
            checked += 1;
        }
    }
    assert!(checked > 60, "{checked}");
}

/// Functions refused only in stepComplete-less states are also refused after an illegal call
/// moved the instance to the error state; reset gets it going again.
#[test]
fn error_state_recovers_through_reset() {
    let mut f = reach(Init);
    assert_eq!(f.step(H), ERROR);
    assert_eq!(f.set_real(Integrator::VR_U, 1.0), ERROR);
    unsafe { assert_eq!(fmi2Reset(f.c), OK) };
    f.init();
    assert_eq!(f.step(H), OK);
}
