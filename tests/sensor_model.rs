//! The shipped `QuadrotorSensor` model through the exported C functions, in process: exact
//! pass-through by default, the measurement against quadcore's noise stream bit for bit, the
//! zero-order hold after a step, the stream restarted by `fmi2Reset` and a new instance and
//! carried by the FMU state (get/set and serialized), seeds that differ, and refused values.

mod common;

use common::*;
use quadcore::noise::Normal;
use quadrotor_fmu::models::Sensor;

const MEASURED: [&str; 12] = [
    "measured.x",
    "measured.y",
    "measured.z",
    "measured.phi",
    "measured.theta",
    "measured.psi",
    "measured.vx",
    "measured.vy",
    "measured.vz",
    "measured.phi_dot",
    "measured.theta_dot",
    "measured.psi_dot",
];

/// Sigmas of the test: 1 mm, 1 mrad on the pose, 0 on the rates but `vz` (0.01 m/s).
const SIGMA: [f64; 12] = [
    1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 0.0, 0.0, 1e-2, 0.0, 0.0, 0.0,
];

fn truth(k: usize) -> [f64; 12] {
    std::array::from_fn(|i| ((k as f64) * 1e-3 * (i + 1) as f64).sin() + i as f64)
}

fn set_inputs(f: &Fmu, v: &[f64; 12]) {
    let vrs = vrs::<Sensor>(&POSE_AND_RATES);
    assert_eq!(
        unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 12, v.as_ptr()) },
        OK,
        "{:?}",
        f.logs()
    );
}

fn outputs(f: &Fmu) -> [f64; 12] {
    let vrs = vrs::<Sensor>(&MEASURED);
    let mut v = [f64::NAN; 12];
    assert_eq!(
        unsafe { fmi2GetReal(f.c, vrs.as_ptr(), 12, v.as_mut_ptr()) },
        OK,
        "{:?}",
        f.logs()
    );
    v
}

/// An initialised sensor with `SIGMA`, the biases `bias` and `seed`.
fn sensor(seed: i32, bias: [f64; 12]) -> Fmu {
    let f = Fmu::new::<Sensor>();
    configure(&f, seed, bias);
    f.init();
    f
}

fn configure(f: &Fmu, seed: i32, bias: [f64; 12]) {
    for (i, axis) in POSE_AND_RATES.iter().enumerate() {
        assert_eq!(
            f.set_real(vr::<Sensor>(&format!("sigma.{axis}")), SIGMA[i]),
            OK
        );
        assert_eq!(
            f.set_real(vr::<Sensor>(&format!("bias.{axis}")), bias[i]),
            OK
        );
    }
    assert_eq!(f.set_integer(vr::<Sensor>("seed"), seed), OK);
}

/// `steps` steps: set the truth of step k, read the measurement, step; the measurements.
fn run(f: &mut Fmu, k0: usize, steps: usize) -> Vec<[f64; 12]> {
    (k0..k0 + steps)
        .map(|k| {
            set_inputs(f, &truth(k));
            let m = outputs(f);
            assert_eq!(f.step(H), OK, "{:?}", f.logs());
            m
        })
        .collect()
}

fn bits(v: &[[f64; 12]]) -> Vec<[u64; 12]> {
    v.iter().map(|m| m.map(f64::to_bits)).collect()
}

#[test]
fn default_parameters_pass_the_truth_through_bit_for_bit() {
    let mut f = Fmu::initialized::<Sensor>();
    for k in 0..200 {
        let mut t = truth(k);
        t[0] = -0.0;
        t[7] = -1e-300;
        set_inputs(&f, &t);
        assert_eq!(
            outputs(&f).map(f64::to_bits),
            t.map(f64::to_bits),
            "step {k}"
        );
        assert_eq!(f.step(H), OK);
        assert_eq!(
            outputs(&f).map(f64::to_bits),
            t.map(f64::to_bits),
            "held, step {k}"
        );
    }
}

#[test]
fn measurement_is_truth_plus_bias_plus_sigma_times_quadcores_stream() {
    let mut bias = [0.0; 12];
    bias[2] = 0.05;
    bias[5] = -0.01;
    let seed = -123_456_789;
    let mut f = sensor(seed, bias);
    // The seed's 32 bits, as the documentation says.
    let mut stream = Normal::from_seed(u64::from(seed as u32));
    for k in 0..300 {
        let t = truth(k);
        set_inputs(&f, &t);
        let m = outputs(&f);
        for i in 0..12 {
            let z = stream.sample();
            let e = bias[i] + SIGMA[i] * z;
            let want = if e == 0.0 { t[i] } else { t[i] + e };
            assert_eq!(m[i].to_bits(), want.to_bits(), "step {k}, {}", MEASURED[i]);
        }
        assert_eq!(f.step(H), OK);
        // Zero-order hold: read after the step, the outputs are this step's measurement.
        assert_eq!(outputs(&f).map(f64::to_bits), m.map(f64::to_bits));
    }
}

#[test]
fn reset_new_instances_and_fmu_states_reproduce_the_stream() {
    let bias = [0.0; 12];
    let mut f = sensor(42, bias);
    let first = bits(&run(&mut f, 0, 100));
    // Another instance, same seed: the same stream; another seed: another one.
    let mut g = sensor(42, bias);
    assert_eq!(bits(&run(&mut g, 0, 100)), first);
    let mut h = sensor(43, bias);
    let other = run(&mut h, 0, 100);
    assert!(bits(&other)
        .iter()
        .zip(&first)
        .all(|(a, b)| a[0] != b[0] && a[8] != b[8]));
    // fmi2Reset: back to the start values; set the same parameters, the same stream.
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    f.t = 0.0;
    configure(&f, 42, bias);
    f.init();
    assert_eq!(bits(&run(&mut f, 0, 100)), first);
    // FMU state at step 100 (get/set and serialized): the rest of the run again, bit for bit.
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0;
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK);
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), OK);
    }
    let mut buf = vec![0u8; size];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, buf.as_mut_ptr().cast(), size),
            OK
        )
    };
    let t = f.t;
    let rest = bits(&run(&mut f, 100, 150));
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, s), OK) };
    f.t = t;
    assert_eq!(bits(&run(&mut f, 100, 150)), rest, "get/set state");
    let mut s2: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(f.c, buf.as_ptr().cast(), size, &mut s2),
            OK
        );
        assert_eq!(fmi2SetFMUstate(f.c, s2), OK);
    }
    f.t = t;
    assert_eq!(bits(&run(&mut f, 100, 150)), rest, "serialized state");
    // Into a fresh instance: the same continuation.
    let mut fresh = sensor(7, bias);
    unsafe { assert_eq!(fmi2SetFMUstate(fresh.c, s2), OK) };
    fresh.t = t;
    assert_eq!(
        bits(&run(&mut fresh, 100, 150)),
        rest,
        "state in another instance"
    );
    unsafe {
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s2), OK);
    }
}

#[test]
fn a_tunable_sigma_scales_the_same_stream_and_the_seed_is_fixed() {
    let bias = [0.0; 12];
    let mut f = sensor(9, bias);
    let mut g = sensor(9, bias);
    run(&mut f, 0, 10);
    run(&mut g, 0, 10);
    assert_eq!(g.set_real(vr::<Sensor>("sigma.x"), 2e-3), OK);
    let (a, b) = (run(&mut f, 10, 20), run(&mut g, 10, 20));
    for (k, (a, b)) in a.iter().zip(&b).enumerate() {
        let t = truth(10 + k)[0];
        let (ea, eb) = (a[0] - t, b[0] - t);
        assert!((eb - 2.0 * ea).abs() < 1e-15, "step {k}: {ea} {eb}");
        assert_eq!(a[1].to_bits(), b[1].to_bits());
    }
    assert_eq!(f.set_integer(vr::<Sensor>("seed"), 1), ERROR);
    f.assert_logged("seed");
}

#[test]
fn bad_values_are_refused_naming_the_variable() {
    let mut f = Fmu::initialized::<Sensor>();
    assert_eq!(f.set_real(vr::<Sensor>("sigma.theta"), -1.0), DISCARD);
    f.assert_logged("sigma.theta");
    assert_eq!(
        f.real(vr::<Sensor>("sigma.theta")),
        0.0,
        "the old value kept"
    );
    assert_eq!(f.set_real(vr::<Sensor>("bias.z"), 1e7), DISCARD);
    f.assert_logged("bias.z");
    assert_eq!(f.set_real(vr::<Sensor>("x"), f64::NAN), DISCARD);
    assert_eq!(f.step(H), OK);
    let g = Fmu::new::<Sensor>();
    assert_eq!(g.set_real(vr::<Sensor>("sigma.vx"), f64::INFINITY), DISCARD);
    assert_eq!(g.set_real(vr::<Sensor>("sigma.vx"), 2e6), OK);
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(g.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            OK
        );
        assert_eq!(fmi2EnterInitializationMode(g.c), OK);
        assert_eq!(fmi2ExitInitializationMode(g.c), ERROR);
    }
    g.assert_logged("sigma.vx");
}
