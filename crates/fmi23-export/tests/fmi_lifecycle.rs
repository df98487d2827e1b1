//! Lifecycle, instantiation, logging and status functions through the exported C API.

mod common;
use common::*;
use std::ffi::{CStr, CString};

#[test]
fn version_and_platform() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
        assert_eq!(
            CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(),
            "default"
        );
    }
}

#[test]
fn full_lifecycle() {
    let mut f = Fmu::new::<Integrator>();
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(f.c, fmi2True, 1e-6, 0.0, fmi2True, 1.0),
            OK
        );
    }
    assert_eq!(f.set_real(Integrator::VR_K, 3.0), OK);
    assert_eq!(f.set_real(Integrator::VR_Y0, 1.5), OK);
    assert_eq!(f.set_integer(Integrator::VR_MODE, 2), OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(f.set_real(Integrator::VR_U, 0.5), OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), OK);
    }
    assert_eq!(f.real(Integrator::VR_Y), 1.5);
    assert_eq!(f.real(Integrator::VR_KY), 1.5);
    assert_eq!(f.real(Integrator::VR_TWO_K), 6.0);
    for _ in 0..100 {
        assert_eq!(f.step(H), OK);
    }
    assert_eq!(f.get_integer(Integrator::VR_STEPS), (OK, 100));
    assert!(f.real(Integrator::VR_Y) > 1.5);
    let mut t = 0.0;
    unsafe {
        assert_eq!(fmi2GetRealStatus(f.c, fmi2LastSuccessfulTime, &mut t), OK);
        assert!((t - 0.1).abs() < 1e-12, "{t}");
        let mut b = 7;
        assert_eq!(fmi2GetBooleanStatus(f.c, fmi2Terminated, &mut b), OK);
        assert_eq!(b, fmi2False);
        assert_eq!(fmi2Terminate(f.c), OK);
        assert_eq!(f.get_integer(Integrator::VR_STEPS), (OK, 100));
        assert_eq!(fmi2Reset(f.c), OK);
    }
    f.t = 0.0;
    f.init();
    assert_eq!(f.get_integer(Integrator::VR_STEPS), (OK, 0));
    assert_eq!(f.real(Integrator::VR_Y), 0.5, "reset restores the defaults");
    assert_eq!(f.step(H), OK);
}

#[test]
fn wrong_guid_returns_null_and_logs() {
    let (c, log, _cb) = instantiate_raw(
        "{00000000-dead-beef-0000-000000000000}",
        fmi2CoSimulation,
        false,
    );
    assert!(c.is_null());
    let logs = log.take();
    assert_eq!(logs.len(), 1, "{logs:?}");
    assert_eq!(logs[0].status, fmi2Status::fmi2Error as i32);
    assert_eq!(logs[0].format, "%s");
    assert!(logs[0].message.contains("no model with GUID"), "{logs:?}");
    assert_eq!(logs[0].instance, "inst");
}

#[test]
fn model_exchange_is_refused() {
    let (c, log, _cb) = instantiate_raw(Integrator::GUID, fmi2ModelExchange, true);
    assert!(c.is_null());
    assert!(log
        .take()
        .iter()
        .any(|r| r.message.contains("co-simulation only")));
}

#[test]
fn null_callbacks_and_logger_are_handled() {
    let name = CString::new("x").unwrap();
    let guid = CString::new(Integrator::GUID).unwrap();
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(c.is_null());
        let cb = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        assert!(c.is_null());
        // NULL instance name / GUID
        let log = TestLogger::new();
        let cb = log.callbacks();
        assert!(fmi2Instantiate(
            std::ptr::null(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0
        )
        .is_null());
        assert!(fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            std::ptr::null(),
            std::ptr::null(),
            &cb,
            0,
            0
        )
        .is_null());
        assert_eq!(log.take().len(), 2);
    }
}

#[test]
fn null_instance_is_an_error() {
    let n = std::ptr::null_mut();
    let vr = 0u32;
    let mut v = 0.0;
    unsafe {
        assert_eq!(fmi2DoStep(n, 0.0, H, 0), ERROR);
        assert_eq!(fmi2GetReal(n, &vr, 1, &mut v), ERROR);
        assert_eq!(fmi2SetReal(n, &vr, 1, &v), ERROR);
        assert_eq!(fmi2EnterInitializationMode(n), ERROR);
        assert_eq!(fmi2Terminate(n), ERROR);
        assert_eq!(fmi2Reset(n), ERROR);
        fmi2FreeInstance(n);
    }
}

#[test]
fn instances_are_independent_and_dispatch_on_guid() {
    let mut a = Fmu::initialized::<Integrator>();
    let e = Fmu::initialized::<Echo>();
    let b = Fmu::initialized::<Integrator>();
    assert_eq!(a.set_real(Integrator::VR_U, 5.0), OK);
    assert_eq!(a.step(H), OK);
    assert_eq!(a.get_integer(Integrator::VR_STEPS), (OK, 1));
    assert_eq!(b.get_integer(Integrator::VR_STEPS), (OK, 0));
    assert_eq!(e.set_real(0, 4.25), OK);
    assert_eq!(e.real(3), 4.25);
}

#[test]
fn unsupported_functions_return_error_and_log() {
    let f = Fmu::initialized::<Integrator>();
    let vr = Integrator::VR_Y;
    let order = 1;
    let mut v = 0.0;
    unsafe {
        assert_eq!(
            fmi2GetDirectionalDerivative(f.c, &vr, 1, &vr, 1, &v, &mut v),
            ERROR
        );
    }
    f.assert_logged("providesDirectionalDerivative=false");
    let f = Fmu::initialized::<Integrator>();
    unsafe { assert_eq!(fmi2SetRealInputDerivatives(f.c, &vr, 1, &order, &v), ERROR) };
    f.assert_logged("canInterpolateInputs=false");
    let f = Fmu::initialized::<Integrator>();
    unsafe {
        assert_eq!(
            fmi2GetRealOutputDerivatives(f.c, &vr, 1, &order, &mut v),
            ERROR
        )
    };
    f.assert_logged("maxOutputDerivativeOrder=0");
    let f = Fmu::initialized::<Integrator>();
    unsafe { assert_eq!(fmi2CancelStep(f.c), ERROR) };
    f.assert_logged("illegal call sequence");
}

/// Regression: a status kind the function does not provide returned fmi2Error and broke the
/// instance. FMI 2.0 says fmi2Discard, the instance unchanged (it steps on).
#[test]
fn unsupported_status_kinds_are_discarded_and_the_instance_goes_on() {
    let f = Fmu::initialized::<Integrator>();
    unsafe {
        let mut s = OK;
        assert_eq!(fmi2GetStatus(f.c, fmi2DoStepStatus, &mut s), DISCARD);
        f.assert_logged("status kind 0 is not provided");
        let mut i = 0;
        assert_eq!(fmi2GetIntegerStatus(f.c, fmi2DoStepStatus, &mut i), DISCARD);
        let mut p: fmi2String = std::ptr::null();
        assert_eq!(fmi2GetStringStatus(f.c, fmi2PendingStatus, &mut p), DISCARD);
        let mut x = 0.0;
        assert_eq!(fmi2GetRealStatus(f.c, fmi2DoStepStatus, &mut x), DISCARD);
        assert_eq!(fmi2GetRealStatus(f.c, 12345, &mut x), DISCARD);
        let mut b = 0;
        assert_eq!(fmi2GetBooleanStatus(f.c, -1, &mut b), DISCARD);
        assert_eq!((x, b, i), (0.0, 0, 0), "nothing written");
        // A NULL value pointer is still an error.
        assert_eq!(
            fmi2GetRealStatus(f.c, fmi2LastSuccessfulTime, std::ptr::null_mut()),
            ERROR
        );
    }
    let mut f = Fmu::initialized::<Integrator>();
    unsafe {
        let mut s = OK;
        assert_eq!(fmi2GetStatus(f.c, fmi2DoStepStatus, &mut s), DISCARD);
    }
    assert_eq!(f.step(H), OK, "the instance is unchanged and steps on");
    assert_eq!(f.get_integer(Integrator::VR_STEPS), (OK, 1));
}

/// Regression: the logger ran while the instance was borrowed, so a logger calling back into
/// the FMU re-entered it. The inner calls are refused with fmi2Error, unlogged, and the outer
/// call and the instance go on.
#[test]
fn a_logger_that_calls_back_into_the_fmu_is_refused() {
    use std::sync::{Arc, Mutex};
    let mut f = Fmu::initialized::<Integrator>();
    let seen: Arc<Mutex<Vec<fmi2Status>>> = Arc::default();
    let c = f.c as usize;
    let sink = Arc::clone(&seen);
    f.log.set_hook(Some(Box::new(move |_r: &Record| {
        let c = c as fmi2Component;
        let mut y = 0.0;
        let vr = Integrator::VR_Y;
        let mut st = std::ptr::null_mut();
        let statuses = unsafe {
            [
                fmi2DoStep(c, 0.0, H, fmi2True),
                fmi2GetReal(c, &vr, 1, &mut y),
                fmi2SetReal(c, &vr, 1, &y),
                fmi2GetFMUstate(c, &mut st),
                fmi2Reset(c),
                fmi2Terminate(c),
            ]
        };
        // Would free the instance under the outer call: refused too.
        unsafe { fmi2FreeInstance(c) };
        if let Ok(mut v) = sink.lock() {
            v.extend(statuses);
        }
    })));
    // An outer call that logs: a NaN input is discarded with a message.
    assert_eq!(f.set_real(Integrator::VR_U, f64::NAN), DISCARD);
    f.log.set_hook(None);
    let seen = seen.lock().map(|v| v.clone()).unwrap_or_default();
    assert_eq!(seen, vec![ERROR; 6], "every re-entrant call refused");
    let logs = f.logs();
    assert_eq!(logs.len(), 1, "only the outer call logged: {logs:?}");
    assert!(logs[0].message.contains("not finite"), "{logs:?}");
    // The instance was neither stepped, reset nor freed, and goes on.
    assert_eq!(f.get_integer(Integrator::VR_STEPS), (OK, 0));
    assert_eq!(f.step(H), OK);
    assert_eq!(f.get_integer(Integrator::VR_STEPS), (OK, 1));
}

#[test]
fn debug_logging_categories() {
    let f = Fmu::initialized::<Integrator>();
    let cats = [c"logStatusDiscard".as_ptr(), c"logStatusError".as_ptr()];
    unsafe {
        assert_eq!(
            fmi2SetDebugLogging(f.c, fmi2True, cats.len(), cats.as_ptr()),
            OK
        );
        // Discards and errors are still logged.
        assert_eq!(f.set_real(Integrator::VR_U, f64::NAN), DISCARD);
        let r = f.assert_logged("not finite");
        assert_eq!(r.category, "logStatusDiscard");
        assert_eq!(r.status, DISCARD as i32);
        // Logging off: discards are silent, errors are not.
        assert_eq!(fmi2SetDebugLogging(f.c, fmi2False, 0, std::ptr::null()), OK);
        assert_eq!(f.set_real(Integrator::VR_U, f64::NAN), DISCARD);
        assert!(f.logs().is_empty());
        let bad = [c"noSuchCategory".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(f.c, fmi2True, 1, bad.as_ptr()), ERROR);
        let r = f.assert_logged("unknown log category");
        assert_eq!(r.category, "logStatusError");
    }
}

#[test]
fn messages_are_never_format_strings() {
    // A '%' in a value/name must reach the logger verbatim through "%s".
    let f = Fmu::initialized::<Integrator>();
    let cats = [c"%s%n%s".as_ptr()];
    unsafe {
        assert_eq!(fmi2SetDebugLogging(f.c, fmi2True, 1, cats.as_ptr()), ERROR);
    }
    let r = f.assert_logged("%s%n%s");
    assert_eq!(r.format, "%s");
}
