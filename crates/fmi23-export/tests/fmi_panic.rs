//! A panic inside a model never crosses the C boundary.

mod common;
use common::*;

#[test]
fn panic_in_do_step_is_fatal_and_contained() {
    let mut f = Fmu::initialized::<Integrator>();
    let mut other = Fmu::initialized::<Integrator>();
    assert_eq!(f.step(H), OK);
    assert_eq!(f.set_boolean(Integrator::VR_PANIC, true), OK);
    assert_eq!(f.step(H), FATAL);
    let r = f.assert_logged("panic in the model: test panic requested");
    assert_eq!(r.category, "logStatusFatal");
    assert!(r.message.starts_with("fmi2DoStep"), "{r:?}");
    // Every further call is refused.
    assert_eq!(f.get_real(Integrator::VR_Y).0, ERROR);
    assert_eq!(f.set_boolean(Integrator::VR_PANIC, false), ERROR);
    assert_eq!(f.do_step(f.t, H), ERROR);
    unsafe { assert_eq!(fmi2Reset(f.c), ERROR) };
    f.assert_logged("illegal call sequence: not allowed in state Fatal");
    // The process and other instances are fine.
    assert_eq!(other.step(H), OK);
    assert_eq!(other.get_integer(Integrator::VR_STEPS), (OK, 1));
    // fmi2FreeInstance still releases it (in Drop).
}
