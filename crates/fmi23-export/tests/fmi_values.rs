//! Value access semantics: lookup, type checks, who may set what when, discards and errors.

mod common;
use common::*;

#[test]
fn unknown_value_reference_is_an_error() {
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(f.get_real(999).0, ERROR);
    f.assert_logged("unknown value reference 999");
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(f.set_real(999, 1.0), ERROR);
    f.assert_logged("unknown value reference 999");
}

#[test]
fn type_mismatch_is_an_error() {
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(f.get_integer(Integrator::VR_Y).0, ERROR);
    f.assert_logged("is of type Real, not Integer");
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(f.set_boolean(Integrator::VR_K, true), ERROR);
    f.assert_logged("is of type Real, not Boolean");
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(f.get_real(Integrator::VR_MODE).0, ERROR);
    let f = Fmu::initialized::<Integrator>();
    let vr = Integrator::VR_U;
    let mut s: fmi2String = std::ptr::null();
    unsafe { assert_eq!(fmi2GetString(f.c, &vr, 1, &mut s), ERROR) };
    f.assert_logged("not String");
    let f = Fmu::initialized::<Integrator>();
    let p = c"x".as_ptr();
    unsafe { assert_eq!(fmi2SetString(f.c, &vr, 1, &p), ERROR) };
    let f = Fmu::initialized::<Integrator>();
    unsafe { assert_eq!(fmi2GetString(f.c, &vr, 0, &mut s), OK) };
}

#[test]
fn null_arrays_are_errors() {
    let f = Fmu::initialized::<Integrator>();
    unsafe {
        assert_eq!(
            fmi2GetReal(f.c, std::ptr::null(), 1, std::ptr::null_mut()),
            ERROR
        )
    };
    f.assert_logged("is NULL");
    let f = Fmu::initialized::<Integrator>();
    unsafe {
        assert_eq!(
            fmi2GetReal(f.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        )
    };
}

#[test]
fn outputs_and_calculated_cannot_be_set() {
    for vr in [
        Integrator::VR_Y,
        Integrator::VR_KY,
        Integrator::VR_TWO_K,
        Integrator::VR_Z,
    ] {
        for stage in 0..2 {
            let f = Fmu::new::<Integrator>();
            if stage == 1 {
                f.init();
            }
            assert_eq!(f.set_real(vr, 1.0), ERROR, "vr {vr} stage {stage}");
            f.assert_logged("only inputs and parameters can be set");
        }
    }
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(f.set_integer(Integrator::VR_STEPS, 1), ERROR);
}

#[test]
fn fixed_parameters_only_before_exit_initialization() {
    let f = Fmu::new::<Integrator>();
    assert_eq!(f.set_real(Integrator::VR_Y0, 2.0), OK);
    unsafe { assert_eq!(fmi2EnterInitializationMode(f.c), OK) };
    assert_eq!(f.set_real(Integrator::VR_Y0, 3.0), OK);
    unsafe { assert_eq!(fmi2ExitInitializationMode(f.c), OK) };
    assert_eq!(f.real(Integrator::VR_Y), 3.0);
    assert_eq!(f.set_real(Integrator::VR_Y0, 4.0), ERROR);
    f.assert_logged("fixed parameters can only be set before fmi2ExitInitializationMode");
}

#[test]
fn inputs_any_time_tunables_while_stepping() {
    let mut f = Fmu::new::<Integrator>();
    assert_eq!(f.set_real(Integrator::VR_U, 2.0), OK);
    f.init();
    assert_eq!(f.real(Integrator::VR_KY), 4.0);
    assert_eq!(f.set_real(Integrator::VR_U, 3.0), OK);
    assert_eq!(
        f.real(Integrator::VR_KY),
        6.0,
        "outputs refreshed after a set"
    );
    assert_eq!(f.set_real(Integrator::VR_K, 5.0), OK);
    assert_eq!(f.real(Integrator::VR_TWO_K), 10.0, "apply_parameters ran");
    assert_eq!(f.real(Integrator::VR_KY), 15.0);
    assert_eq!(f.step(H), OK);
    assert_eq!(f.set_real(Integrator::VR_K, 1.0), OK);
    assert_eq!(f.step(H), OK);
}

#[test]
fn nan_and_infinite_inputs_are_discarded() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut f = Fmu::initialized::<Integrator>();
        assert_eq!(f.set_real(Integrator::VR_U, 2.0), OK);
        assert_eq!(f.set_real(Integrator::VR_U, bad), DISCARD);
        let r = f.assert_logged("u: value");
        assert_eq!(r.status, DISCARD as i32);
        assert_eq!(f.real(Integrator::VR_KY), 4.0, "value not stored");
        assert_eq!(f.step(H), OK, "instance goes on");
    }
}

#[test]
fn invalid_tunable_is_discarded_and_restored() {
    let mut f = Fmu::initialized::<Integrator>();
    for _ in 0..3 {
        assert_eq!(f.step(H), OK);
    }
    let before = (f.real(Integrator::VR_Y), f.real(Integrator::VR_TWO_K));
    assert_eq!(f.set_real(Integrator::VR_K, -1.0), DISCARD);
    let r = f.assert_logged("k: must be > 0");
    assert!(r.message.contains("refused"), "{r:?}");
    assert_eq!(f.real(Integrator::VR_K), 2.0);
    assert_eq!(
        (f.real(Integrator::VR_Y), f.real(Integrator::VR_TWO_K)),
        before
    );
    assert_eq!(f.step(H), OK);
    // Same sequence without the refused set gives the same result.
    let mut g = Fmu::initialized::<Integrator>();
    for _ in 0..4 {
        assert_eq!(g.step(H), OK);
    }
    assert_eq!(
        f.real(Integrator::VR_Y).to_bits(),
        g.real(Integrator::VR_Y).to_bits()
    );
}

#[test]
fn invalid_start_values_fail_exit_initialization() {
    let f = Fmu::new::<Integrator>();
    assert_eq!(
        f.set_integer(Integrator::VR_MODE, 7),
        OK,
        "stored without validation"
    );
    assert_eq!(f.set_real(Integrator::VR_K, -2.0), OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), ERROR);
    }
    f.assert_logged("invalid start values: k: must be > 0");
    // error state: stepping refused, reset allowed
    assert_eq!(f.do_step(0.0, H), ERROR);
    unsafe { assert_eq!(fmi2Reset(f.c), OK) };
    f.init();
}

#[test]
fn non_finite_output_is_an_error() {
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(f.set_boolean(Integrator::VR_NAN, true), OK);
    assert_eq!(f.get_real(Integrator::VR_KY).0, ERROR);
    f.assert_logged("output ky is not finite");
}

#[test]
fn step_arguments_are_checked() {
    for (t, h, what) in [
        (0.0, 0.0, "positive"),
        (0.0, -H, "positive"),
        (0.0, f64::NAN, "positive"),
        (0.5, H, "does not match"),
        (f64::NAN, H, "does not match"),
    ] {
        let f = Fmu::initialized::<Integrator>();
        assert_eq!(f.do_step(t, h), ERROR, "t={t} h={h}");
        f.assert_logged(what);
    }
    // A tiny relative mismatch (accumulated rounding) is accepted.
    let mut f = Fmu::initialized::<Integrator>();
    for _ in 0..10 {
        assert_eq!(f.step(0.1), OK);
    }
    assert_eq!(f.do_step(1.0, 0.1), OK, "t = 0.1*10 summed vs 1.0");
    // Variable step sizes are fine.
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(f.do_step(0.0, 0.01), OK);
    assert_eq!(f.do_step(0.01, 0.5), OK);
}

#[test]
fn integer_and_boolean_roundtrip() {
    let f = Fmu::initialized::<Echo>();
    assert_eq!(f.set_integer(1, -42), OK);
    assert_eq!(f.set_boolean(2, true), OK);
    assert_eq!(f.get_integer(4), (OK, -42));
    assert_eq!(f.get_boolean(5), (OK, fmi2True));
    let vrs = [0u32, 3];
    let vals = [1.25, 0.0];
    let mut out = [0.0; 2];
    unsafe {
        assert_eq!(fmi2SetReal(f.c, vrs.as_ptr(), 1, vals.as_ptr()), OK);
        assert_eq!(fmi2GetReal(f.c, vrs.as_ptr(), 2, out.as_mut_ptr()), OK);
    }
    assert_eq!(out, [1.25, 1.25]);
}

/// One call setting several values: the run of inputs at its start (the glue's fast path) and
/// what follows (the general path) keep the rules of single calls, in order.
#[test]
fn a_call_mixing_inputs_and_other_values_keeps_the_rules() {
    let set = |f: &Fmu, vr: &[u32], v: &[f64]| unsafe {
        fmi2SetReal(f.c, vr.as_ptr(), vr.len(), v.as_ptr())
    };
    let (u, k, y) = (Integrator::VR_U, Integrator::VR_K, Integrator::VR_Y);
    // Inputs, then a tunable parameter: both stored, the parameter applied (ky = k·u = 3·5).
    let mut f = Fmu::initialized::<Integrator>();
    assert_eq!(set(&f, &[u, u, k], &[2.0, 5.0, 3.0]), OK);
    assert_eq!(
        f.real(Integrator::VR_KY),
        15.0,
        "the last u of the call, and k"
    );
    assert_eq!(f.step(H), OK);
    // An input, a NaN input (discarded), an input: Discard, the last finite one stored.
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(set(&f, &[u, u, u], &[2.0, f64::NAN, 7.0]), DISCARD);
    f.assert_logged("u: value NaN is not finite");
    let k0 = f.real(k);
    assert_eq!(f.real(Integrator::VR_KY), k0 * 7.0);
    // An input, a tunable, an output: Error, the input stays stored, the tunable is put back.
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(set(&f, &[u, k, y], &[4.0, 9.0, 0.0]), ERROR);
    f.assert_logged("only inputs and parameters can be set");
    assert_eq!(f.real(k), k0, "k put back");
    assert_eq!(
        f.real(Integrator::VR_KY),
        k0 * 4.0,
        "the input stays stored"
    );
    // An input, then an unknown value reference: Error, the input stored.
    let f = Fmu::initialized::<Integrator>();
    assert_eq!(set(&f, &[u, 999], &[6.0, 1.0]), ERROR);
    f.assert_logged("unknown value reference 999");
    assert_eq!(f.real(Integrator::VR_KY), k0 * 6.0);
}
