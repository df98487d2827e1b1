//! Concurrency: N threads × M instances each running the paper scenario closed loop
//! (QuadrotorScenario → QuadrotorController ↔ QuadrotorPlant through the C API, every law) give
//! exactly the bits of the same loops run one after the other. No global mutable state, no
//! shared scratch memory between instances.

mod common;

use common::*;
use quadrotor_fmu::models::{Controller, Plant, Scenario};

const THREADS: usize = 4;
const PER_THREAD: usize = 3;
const STEPS: usize = 5000;

/// One closed loop, advanced a step at a time so that several can be interleaved.
struct Loop {
    scenario: Fmu,
    ctrl: Fmu,
    plant: Fmu,
    bits: Vec<u64>,
}

fn get(f: &Fmu, vr: &[u32]) -> Vec<f64> {
    let mut v = vec![0.0; vr.len()];
    unsafe { assert_eq!(fmi2GetReal(f.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()), OK) };
    v
}

fn set(f: &Fmu, vr: &[u32], v: &[f64]) {
    unsafe { assert_eq!(fmi2SetReal(f.c, vr.as_ptr(), vr.len(), v.as_ptr()), OK) };
}

impl Loop {
    /// Loop `id`: the controller law and the disturbance gain depend on it.
    fn new(id: usize) -> Loop {
        let ctrl = Fmu::new::<Controller>();
        assert_eq!(
            ctrl.set_integer(vr::<Controller>("controller"), (id % 4) as i32 + 1),
            OK
        );
        ctrl.init();
        let scenario = Fmu::new::<Scenario>();
        let gain = 0.5 + 0.1 * id as f64;
        assert_eq!(
            scenario.set_real(vr::<Scenario>("disturbance_gain"), gain),
            OK
        );
        scenario.init();
        Loop {
            scenario,
            ctrl,
            plant: Fmu::initialized::<Plant>(),
            bits: Vec::with_capacity(STEPS * 16),
        }
    }

    fn step(&mut self) {
        let h = 1e-3;
        let pose = get(&self.plant, &vrs::<Plant>(&POSE_AND_RATES));
        let refs = get(
            &self.scenario,
            &vrs::<Scenario>(&["x_ref", "y_ref", "z_ref", "psi_ref"]),
        );
        let d = get(
            &self.scenario,
            &vrs::<Scenario>(&["d_x", "d_y", "d_z", "d_phi", "d_theta", "d_psi"]),
        );
        let mut c_in = refs;
        c_in.extend_from_slice(&pose);
        let mut names = vec!["x_ref", "y_ref", "z_ref", "psi_ref"];
        names.extend(POSE_AND_RATES);
        set(&self.ctrl, &vrs::<Controller>(&names), &c_in);
        let u = get(
            &self.ctrl,
            &vrs::<Controller>(&["thrust", "tau_x", "tau_y", "tau_z"]),
        );
        let mut p_in = u.clone();
        p_in.extend_from_slice(&d);
        set(
            &self.plant,
            &vrs::<Plant>(&[
                "thrust", "tau_x", "tau_y", "tau_z", "d_x", "d_y", "d_z", "d_phi", "d_theta",
                "d_psi",
            ]),
            &p_in,
        );
        set(
            &self.scenario,
            &vrs::<Scenario>(&[
                "x", "y", "z", "phi", "theta", "psi", "thrust", "tau_x", "tau_y", "tau_z",
            ]),
            &[&pose[..6], &u[..]].concat(),
        );
        assert_eq!(self.plant.step(h), OK);
        assert_eq!(self.ctrl.step(h), OK);
        assert_eq!(self.scenario.step(h), OK);
        self.bits.extend(pose.iter().chain(&u).map(|v| v.to_bits()));
    }

    /// Every pose and command, then the scenario's metrics, as bits.
    fn finish(mut self) -> Vec<u64> {
        let metrics = get(
            &self.scenario,
            &vrs::<Scenario>(&["ise.x", "ise.y", "ise.z", "chatter", "peak_tilt"]),
        );
        self.bits.extend(metrics.iter().map(|v| v.to_bits()));
        self.bits
    }
}

/// `PER_THREAD` loops interleaved step by step in this thread.
fn run_interleaved(ids: &[usize]) -> Vec<Vec<u64>> {
    let mut loops: Vec<Loop> = ids.iter().map(|&id| Loop::new(id)).collect();
    for _ in 0..STEPS {
        for l in &mut loops {
            l.step();
        }
    }
    loops.into_iter().map(Loop::finish).collect()
}

#[test]
fn threads_times_instances_give_the_serial_bits() {
    let n = THREADS * PER_THREAD;
    let serial: Vec<Vec<u64>> = (0..n).map(|id| run_interleaved(&[id]).remove(0)).collect();
    let parallel: Vec<Vec<Vec<u64>>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                s.spawn(move || {
                    let ids: Vec<usize> = (0..PER_THREAD).map(|i| t * PER_THREAD + i).collect();
                    run_interleaved(&ids)
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a loop thread panicked"))
            .collect()
    });
    for (t, per_thread) in parallel.iter().enumerate() {
        for (i, bits) in per_thread.iter().enumerate() {
            let id = t * PER_THREAD + i;
            assert_eq!(bits.len(), STEPS * 16 + 5);
            assert!(
                *bits == serial[id],
                "thread {t}, instance {i} (loop {id}) differs from the serial run"
            );
        }
    }
    // The loops differ from one another (the comparison is not vacuous).
    assert_ne!(serial[0], serial[1]);
    assert_ne!(serial[0], serial[4]);
}
