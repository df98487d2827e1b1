//! FMU state get/set/free and serialization: restoring reproduces the rest of a run bit for bit;
//! corrupt, truncated or foreign states are refused.

mod common;
use common::*;

const N: usize = 200;

fn run_rest(f: &mut Fmu, steps: usize) -> Vec<u64> {
    let mut out = Vec::with_capacity(steps);
    for i in 0..steps {
        // vary the input and a tunable gain along the way
        assert_eq!(f.set_real(Integrator::VR_U, (i as f64 * 0.1).sin()), OK);
        if i % 50 == 25 {
            assert_eq!(f.set_real(Integrator::VR_K, 1.0 + i as f64 / 100.0), OK);
        }
        assert_eq!(f.step(H), OK);
        out.push(f.real(Integrator::VR_Y).to_bits());
        out.push(f.real(Integrator::VR_Z).to_bits());
    }
    out
}

fn get_state(f: &Fmu) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    unsafe { assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK) };
    assert!(!s.is_null());
    s
}

fn serialize(f: &Fmu, s: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0usize;
    unsafe {
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), OK);
        let mut buf = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr().cast(), size),
            OK
        );
        buf
    }
}

fn deserialize(f: &Fmu, buf: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let r = unsafe { fmi2DeSerializeFMUstate(f.c, buf.as_ptr().cast(), buf.len(), &mut s) };
    (r, s)
}

fn free(f: &Fmu, mut s: fmi2FMUstate) {
    unsafe { assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK) };
    assert!(s.is_null());
}

#[test]
fn get_set_state_reproduces_the_rest_bit_for_bit() {
    let mut f = Fmu::initialized::<Integrator>();
    run_rest(&mut f, 37);
    let s = get_state(&f);
    let t_saved = f.t;
    let first = run_rest(&mut f, N);
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, s), OK) };
    f.t = t_saved;
    let second = run_rest(&mut f, N);
    assert_eq!(first, second);
    // Reuse of an existing state pointer.
    let mut s2 = s;
    unsafe { assert_eq!(fmi2GetFMUstate(f.c, &mut s2), OK) };
    assert_eq!(s2, s, "existing allocation reused");
    free(&f, s);
}

#[test]
fn serialized_state_reproduces_the_rest_in_another_instance() {
    let mut f = Fmu::initialized::<Integrator>();
    run_rest(&mut f, 41);
    let s = get_state(&f);
    let buf = serialize(&f, s);
    free(&f, s);
    let t_saved = f.t;
    let first = run_rest(&mut f, N);

    let mut g = Fmu::initialized::<Integrator>();
    let (r, s) = deserialize(&g, &buf);
    assert_eq!(r, OK, "{:?}", g.logs());
    unsafe { assert_eq!(fmi2SetFMUstate(g.c, s), OK) };
    free(&g, s);
    g.t = t_saved;
    let second = run_rest(&mut g, N);
    assert_eq!(first, second);
    // Deterministic encoding.
    let s = get_state(&g);
    let again = serialize(&g, s);
    free(&g, s);
    let s = get_state(&f);
    assert_eq!(again, serialize(&f, s));
    free(&f, s);
}

#[test]
fn bad_buffers_are_refused() {
    let f = Fmu::initialized::<Integrator>();
    let s = get_state(&f);
    let buf = serialize(&f, s);
    free(&f, s);

    let check = |bytes: &[u8], needle: &str| {
        let g = Fmu::initialized::<Integrator>();
        let (r, st) = deserialize(&g, bytes);
        assert_eq!(r, ERROR, "{needle}");
        assert!(st.is_null());
        g.assert_logged(needle);
    };
    check(&buf[..buf.len() - 1], "truncated");
    check(&buf[..10], "truncated");
    check(&[], "truncated");
    let mut corrupt = buf.clone();
    let mid = corrupt.len() / 2;
    corrupt[mid] ^= 0x01;
    check(&corrupt, "CRC mismatch");
    let mut magic = buf.clone();
    magic[0] = b'X';
    check(&magic, "bad magic");
    let mut version = buf.clone();
    version[8] = 99;
    check(&version, "version");
    let mut longer = buf.clone();
    longer.push(0);
    check(&longer, "length mismatch");

    // A state serialized by another model.
    let e = Fmu::initialized::<Echo>();
    let s = get_state(&e);
    let foreign = serialize(&e, s);
    // ...and a live state of another model.
    let g = Fmu::initialized::<Integrator>();
    unsafe { assert_eq!(fmi2SetFMUstate(g.c, s), ERROR) };
    g.assert_logged("does not belong to model TestIntegrator");
    free(&e, s);
    check(&foreign, "belongs to another model");

    // Wrong buffer size for serialization.
    let f = Fmu::initialized::<Integrator>();
    let s = get_state(&f);
    let mut small = vec![0u8; 4];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, small.as_mut_ptr().cast(), small.len()),
            ERROR
        )
    };
    f.assert_logged("serialized size");
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, std::ptr::null_mut()), ERROR) };
    let _ = s; // freed with the instance's allocator? no: free explicitly below
    let g = Fmu::initialized::<Integrator>();
    free(&g, s);
}

/// Regression: a state taken in Instantiated and set after initialization restored the
/// lifecycle state too, and the next fmi2DoStep failed. The lifecycle state now stays; the
/// model and the time come from the state, parameters applied as at initialization.
#[test]
fn restoring_keeps_the_lifecycle_state() {
    let mut f = Fmu::new::<Integrator>();
    assert_eq!(f.set_real(Integrator::VR_K, 3.0), OK);
    let early = get_state(&f);
    f.init();
    assert_eq!(f.set_real(Integrator::VR_K, 5.0), OK);
    for _ in 0..3 {
        assert_eq!(f.step(H), OK);
    }
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, early), OK) };
    // Still stepComplete, back at t = 0 with k = 3 applied (two_k is derived from it).
    assert_eq!(f.real(Integrator::VR_K), 3.0);
    assert_eq!(f.real(Integrator::VR_TWO_K), 6.0);
    assert_eq!(f.get_integer(Integrator::VR_STEPS), (OK, 0));
    f.t = 0.0;
    assert_eq!(f.step(H), OK, "{:?}", f.logs());

    // A state taken while stepping, set after fmi2Terminate: still terminated.
    let late = get_state(&f);
    unsafe { assert_eq!(fmi2Terminate(f.c), OK) };
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, late), OK) };
    let mut b = 0;
    unsafe { assert_eq!(fmi2GetBooleanStatus(f.c, fmi2Terminated, &mut b), OK) };
    assert_eq!(f.do_step(H, H), ERROR);
    f.assert_logged("illegal call sequence");

    // In `error` a restore is the standard's way to go on: the snapshot's lifecycle state.
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, late), OK) };
    assert_eq!(f.do_step(H, H), OK, "{:?}", f.logs());

    // A state set before initialization stays there too, and is validated at its exit.
    let g = Fmu::new::<Integrator>();
    unsafe { assert_eq!(fmi2SetFMUstate(g.c, late), OK) };
    assert_eq!(g.do_step(H, H), ERROR, "not initialized yet");
    free(&f, early);
    free(&f, late);
}

/// A restored state's parameters are validated: a state holding k = -1 (taken before
/// initialization, where values are not yet checked) is refused once stepping.
#[test]
fn a_state_with_invalid_parameters_is_refused() {
    let f = Fmu::new::<Integrator>();
    assert_eq!(f.set_real(Integrator::VR_K, -1.0), OK);
    let bad = get_state(&f);
    let buf = serialize(&f, bad);
    let g = Fmu::initialized::<Integrator>();
    unsafe { assert_eq!(fmi2SetFMUstate(g.c, bad), ERROR) };
    g.assert_logged("invalid parameters, not restored: k");
    assert_eq!(g.real(Integrator::VR_K), 2.0, "model unchanged");
    // The same through a serialized copy.
    let h = Fmu::initialized::<Integrator>();
    let (r, st) = deserialize(&h, &buf);
    assert_eq!(r, OK);
    unsafe { assert_eq!(fmi2SetFMUstate(h.c, st), ERROR) };
    assert_eq!(h.real(Integrator::VR_K), 2.0);
    free(&h, st);
    free(&f, bad);
}

/// The serialized state carries a hash of the variable table: a state written by a build with
/// another table (same model, same GUID) is refused even with a valid checksum.
#[test]
fn a_state_from_another_variable_table_is_refused() {
    use fmi23_export::model::schema_hash;
    let f = Fmu::initialized::<Integrator>();
    let s = get_state(&f);
    let mut buf = serialize(&f, s);
    free(&f, s);
    let at = 8 + 2 + 2 + Integrator::GUID.len();
    let hash = u32::from_le_bytes(buf[at..at + 4].try_into().unwrap());
    assert_eq!(hash, schema_hash::<Integrator>());
    assert_ne!(schema_hash::<Integrator>(), schema_hash::<Echo>());
    buf[at] ^= 0x5a;
    let n = buf.len() - 4;
    let crc = crc32fast::hash(&buf[..n]).to_le_bytes();
    buf[n..].copy_from_slice(&crc);
    let g = Fmu::initialized::<Integrator>();
    let (r, st) = deserialize(&g, &buf);
    assert_eq!(r, ERROR);
    assert!(st.is_null());
    g.assert_logged("another variable table");
}

/// A forged serialized state (valid checksum) claiming a lifecycle state no fmi2GetFMUstate
/// records (fatal, stepInProgress) is refused when set, even in `error`, where a restore brings
/// back the snapshot's lifecycle state.
#[test]
fn a_forged_lifecycle_state_is_refused() {
    let mut f = Fmu::initialized::<Integrator>();
    let s = get_state(&f);
    let mut buf = serialize(&f, s);
    free(&f, s);
    // The payload ends with the glue's lifecycle state (an enum index) and the stale flag.
    let at = buf.len() - 4 - 2;
    assert_eq!(buf[at], 2, "stepComplete is variant 2");
    for forged in [3u8, 8] {
        buf[at] = forged; // stepInProgress, fatal
        let n = buf.len() - 4;
        let crc = crc32fast::hash(&buf[..n]).to_le_bytes();
        buf[n..].copy_from_slice(&crc);
        let (r, st) = deserialize(&f, &buf);
        assert_eq!(r, OK, "the buffer itself is well formed");
        assert_eq!(f.do_step(5.0, H), ERROR, "into error");
        unsafe { assert_eq!(fmi2SetFMUstate(f.c, st), ERROR) };
        f.assert_logged("which no fmi2GetFMUstate records");
        free(&f, st);
    }
    assert_eq!(f.step(H), ERROR, "still in error, not fatal: reset works");
    unsafe { assert_eq!(fmi2Reset(f.c), OK) };
}
