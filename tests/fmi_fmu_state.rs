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

    let mut g = Fmu::new::<Integrator>();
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

#[test]
fn restoring_brings_back_the_glue_state() {
    let mut f = Fmu::initialized::<Integrator>();
    assert_eq!(f.step(H), OK);
    let s = get_state(&f);
    unsafe { assert_eq!(fmi2Terminate(f.c), OK) };
    assert_eq!(f.step(H), ERROR);
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, s), OK) };
    assert_eq!(f.do_step(H, H), OK, "time and stepComplete restored");
    free(&f, s);
}
