//! Shared by the native benchmarks (`bench/criterion/fmi.rs`) and the allocation test
//! (`tests/alloc_free.rs`): instances of the models driven through the exported fmi2 C
//! functions, exactly as a C master would, and the same closed loop written against quadcore
//! directly (the floor).
#![allow(dead_code)]

use std::ffi::CString;

use quadcore::controller::{Measurement, Reference};
use quadcore::{scenario, ControllerParams, PlantParams};
use quadrotor_fmu::c_api::*;
use quadrotor_fmu::fmi::model::Model;
use quadrotor_fmu::fmi::testing::TestLogger;
use quadrotor_fmu::fmi::types::*;
use quadrotor_fmu::models::{Controller, Plant, Scenario, Sensor};

pub const OK: fmi2Status = fmi2Status::fmi2OK;

// The loop's variable names, shared with tests/common.
#[path = "names.rs"]
mod names;
pub use names::*;

/// The `main` of the benchmarks counted under callgrind (`instructions.rs`, `container.rs`):
/// `<route> <steps>` runs one route (bench/native.sh, one callgrind run each); no arguments (as
/// `cargo test --benches` runs it) runs every route of `smoke` for 20 steps. Cargo's `--bench`
/// flag is ignored.
pub fn bench_main(run: impl Fn(&str, usize), smoke: &[String]) {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    match args.as_slice() {
        [route, steps] => run(route, steps.parse().expect("steps: a count")),
        _ => smoke.iter().for_each(|r| run(r, 20)),
    }
}

/// The value reference of `name` in model `M`.
pub fn vr<M: Model>(name: &str) -> u32 {
    match M::variables().iter().find(|v| v.name == name) {
        Some(v) => v.vr,
        None => panic!("{} has no variable {name}", M::MODEL_IDENTIFIER),
    }
}

/// The value references of `names`, in order.
pub fn vrs<M: Model, const N: usize>(names: &[&str; N]) -> [u32; N] {
    names.map(|n| vr::<M>(n))
}

/// The value references of every Real output of `M`.
pub fn real_outputs<M: Model>() -> Vec<u32> {
    use quadrotor_fmu::fmi::model::{Access, Causality};
    M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.access, Access::Real { .. }))
        .map(|v| v.vr)
        .collect()
}

/// One instance through the C API (its logger and callbacks live as long as it does).
pub struct Inst {
    pub c: fmi2Component,
    _log: Box<TestLogger>,
    _callbacks: Box<fmi2CallbackFunctions>,
    /// The FMU's time, advanced as the FMU advances its own (`t + h`).
    pub t: f64,
}

impl Inst {
    /// Instantiated (not initialised), logging as asked.
    pub fn new<M: Model>(logging_on: bool) -> Inst {
        let log = TestLogger::new();
        let callbacks = Box::new(log.callbacks());
        let name = CString::new("bench").expect("no NUL");
        let guid = CString::new(M::GUID).expect("no NUL");
        // SAFETY: valid NUL-terminated strings and callbacks that outlive the instance.
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &*callbacks,
                fmi2False,
                if logging_on { fmi2True } else { fmi2False },
            )
        };
        assert!(!c.is_null(), "instantiate {}", M::MODEL_IDENTIFIER);
        Inst {
            c,
            _log: log,
            _callbacks: callbacks,
            t: 0.0,
        }
    }

    /// Instantiated and initialised at t = 0 after `setup` (which may set start values).
    pub fn ready<M: Model>(logging_on: bool, setup: impl FnOnce(&Inst)) -> Inst {
        let i = Inst::new::<M>(logging_on);
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(i.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                OK
            );
            assert_eq!(fmi2EnterInitializationMode(i.c), OK);
            setup(&i);
            assert_eq!(fmi2ExitInitializationMode(i.c), OK, "exit init");
        }
        i
    }

    pub fn set_integer(&self, vr: u32, v: i32) {
        // SAFETY: a live instance, one value.
        assert_eq!(unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }, OK);
    }

    pub fn set_boolean(&self, vr: u32, v: bool) {
        let b = if v { fmi2True } else { fmi2False };
        // SAFETY: a live instance, one value.
        assert_eq!(unsafe { fmi2SetBoolean(self.c, &vr, 1, &b) }, OK);
    }

    #[inline]
    pub fn set(&self, vr: &[u32], v: &[f64]) {
        debug_assert_eq!(vr.len(), v.len());
        // SAFETY: a live instance; both arrays hold vr.len() elements.
        let s = unsafe { fmi2SetReal(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) };
        assert_eq!(s, OK, "fmi2SetReal");
    }

    #[inline]
    pub fn get(&self, vr: &[u32], out: &mut [f64]) {
        debug_assert_eq!(vr.len(), out.len());
        // SAFETY: a live instance; both arrays hold vr.len() elements.
        let s = unsafe { fmi2GetReal(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        assert_eq!(s, OK, "fmi2GetReal");
    }

    #[inline]
    pub fn step(&mut self, h: f64) {
        // SAFETY: a live instance.
        let s = unsafe { fmi2DoStep(self.c, self.t, h, fmi2True) };
        assert_eq!(s, OK, "fmi2DoStep at {}", self.t);
        self.t += h;
    }

    /// fmi2GetFMUstate: a snapshot to go back to with [`Inst::restore`].
    pub fn save(&self) -> (fmi2FMUstate, f64) {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: a live instance and a NULL slot.
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, OK);
        (s, self.t)
    }

    pub fn restore(&mut self, state: &(fmi2FMUstate, f64)) {
        // SAFETY: a live instance and a state it made.
        assert_eq!(unsafe { fmi2SetFMUstate(self.c, state.0) }, OK);
        self.t = state.1;
    }

    pub fn free_state(&self, state: (fmi2FMUstate, f64)) {
        let mut s = state.0;
        // SAFETY: a state this instance made, freed once.
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut s) }, OK);
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// A controller instance (law `kind`, 1–4) ready to step.
pub fn controller_fmu(kind: i32, logging_on: bool) -> Inst {
    Inst::ready::<Controller>(logging_on, |i| {
        i.set_integer(vr::<Controller>("controller"), kind)
    })
}

/// A plant instance ready to step; `max_substep` (s) sets the RK4 sub-step.
pub fn plant_fmu(max_substep: f64, logging_on: bool) -> Inst {
    Inst::ready::<Plant>(logging_on, |i| {
        i.set(&[vr::<Plant>("max_substep")], &[max_substep])
    })
}

/// A scenario instance (the paper's) ready to step.
pub fn scenario_fmu(logging_on: bool) -> Inst {
    Inst::ready::<Scenario>(logging_on, |_| {})
}

/// Value references of the two-FMU loop, resolved once.
pub struct LoopVrs {
    pub plant_out: [u32; 12],
    pub ctrl_in: [u32; 16],
    pub ctrl_out: [u32; 8],
    pub plant_in: [u32; 14],
}

impl Default for LoopVrs {
    fn default() -> Self {
        LoopVrs {
            plant_out: vrs::<Plant, 12>(&POSE_AND_RATES),
            ctrl_in: vrs::<Controller, 16>(&CONTROLLER_INPUTS),
            ctrl_out: vrs::<Controller, 8>(&COMMAND),
            plant_in: vrs::<Plant, 14>(&PLANT_INPUTS),
        }
    }
}

/// The paper loop through the C API, two FMUs, in the order of `quadcore::sim::run` (plant
/// outputs → controller → plant; step plant, then controller), reference and disturbance from
/// `quadcore::scenario`; returns the ISE of x, y, z. Allocates nothing.
pub fn fmi_loop(ctrl: &mut Inst, plant: &mut Inst, v: &LoopVrs, steps: usize, h: f64) -> [f64; 3] {
    let mut ise = [0.0; 3];
    let mut y = [0.0; 12];
    let mut cin = [0.0; 16];
    let mut cmd = [0.0; 8];
    let mut pin = [0.0; 14];
    for k in 0..steps {
        let t = k as f64 * h;
        plant.get(&v.plant_out, &mut y);
        let r = scenario::paper_reference(t);
        cin[..3].copy_from_slice(&r.pos);
        cin[3] = r.psi;
        cin[4..].copy_from_slice(&y);
        ctrl.set(&v.ctrl_in, &cin);
        ctrl.get(&v.ctrl_out, &mut cmd);
        pin[..8].copy_from_slice(&cmd);
        pin[8..].copy_from_slice(&scenario::paper_disturbance(t));
        plant.set(&v.plant_in, &pin);
        for (i, acc) in ise.iter_mut().enumerate() {
            let e = r.pos[i] - y[i];
            *acc += e * e * h;
        }
        plant.step(h);
        ctrl.step(h);
    }
    ise
}

/// The same loop on quadcore directly (no FMI, no log): the floor of [`fmi_loop`].
pub fn core_loop(kind: i32, steps: usize, h: f64) -> [f64; 3] {
    let params = ControllerParams {
        kind: quadcore::ControllerKind::from_code(kind).expect("kind 1-4"),
        ..Default::default()
    };
    let mut ctrl = quadcore::Controller::new(params);
    let mut plant = quadcore::Plant::new(PlantParams::default());
    let mut ise = [0.0; 3];
    for k in 0..steps {
        let t = k as f64 * h;
        let y = plant.outputs();
        let m = Measurement::from_plant(&y);
        let r = scenario::paper_reference(t);
        let o = ctrl.output(&r, &m);
        plant.input.force_torque = [o.thrust, o.tau[0], o.tau[1], o.tau[2]];
        plant.input.omega = o.omega;
        plant.input.disturbance = scenario::paper_disturbance(t);
        for (i, acc) in ise.iter_mut().enumerate() {
            let e = r.pos[i] - y[i];
            *acc += e * e * h;
        }
        plant.step(h).expect("step");
        ctrl.advance(&r, &m, &o, h);
    }
    ise
}

/// Value references of the three-FMU loop (scenario → controller ↔ plant, as the container).
pub struct Loop3Vrs {
    pub two: LoopVrs,
    pub scen_out: [u32; 10],
    pub scen_in: [u32; 14],
    pub ise: [u32; 3],
}

impl Default for Loop3Vrs {
    fn default() -> Self {
        Loop3Vrs {
            two: LoopVrs::default(),
            scen_out: vrs::<Scenario, 10>(&SCENARIO_OUTPUTS),
            scen_in: vrs::<Scenario, 14>(&SCENARIO_INPUTS),
            ise: vrs::<Scenario, 3>(&["ise.x", "ise.y", "ise.z"]),
        }
    }
}

/// The paper loop through the C API with the scenario FMU supplying reference and disturbance
/// and computing the metrics (the work of `QuadrotorLoop.fmu`, without its runtime); returns
/// the scenario's ISE.
pub fn fmi_loop3(
    scen: &mut Inst,
    ctrl: &mut Inst,
    plant: &mut Inst,
    v: &Loop3Vrs,
    steps: usize,
    h: f64,
) -> [f64; 3] {
    let mut y = [0.0; 12];
    let mut rd = [0.0; 10];
    let mut cin = [0.0; 16];
    let mut cmd = [0.0; 8];
    let mut pin = [0.0; 14];
    let mut sin = [0.0; 14];
    for _ in 0..steps {
        scen.get(&v.scen_out, &mut rd);
        plant.get(&v.two.plant_out, &mut y);
        cin[..4].copy_from_slice(&rd[..4]);
        cin[4..].copy_from_slice(&y);
        ctrl.set(&v.two.ctrl_in, &cin);
        ctrl.get(&v.two.ctrl_out, &mut cmd);
        pin[..8].copy_from_slice(&cmd);
        pin[8..].copy_from_slice(&rd[4..]);
        plant.set(&v.two.plant_in, &pin);
        sin[..6].copy_from_slice(&y[..6]);
        sin[6..].copy_from_slice(&cmd);
        scen.set(&v.scen_in, &sin);
        plant.step(h);
        ctrl.step(h);
        scen.step(h);
    }
    let mut ise = [0.0; 3];
    scen.get(&v.ise, &mut ise);
    ise
}

/// A sensor instance ready to step: `sigma` on x, y, z and on φ, θ, ψ (the training cases'
/// pose noise), the other axes exact, the stream of `seed`.
pub fn sensor_fmu(sigma: f64, seed: i32, logging_on: bool) -> Inst {
    Inst::ready::<Sensor>(logging_on, |i| {
        for axis in &POSE_AND_RATES[..6] {
            i.set(&[vr::<Sensor>(&format!("sigma.{axis}"))], &[sigma]);
        }
        i.set_integer(vr::<Sensor>("seed"), seed);
    })
}

/// Value references of the four-FMU loop of `QuadrotorLoop.fmu`.
pub struct Loop4Vrs {
    pub three: Loop3Vrs,
    pub sensor_in: [u32; 12],
    pub sensor_out: [u32; 12],
}

impl Default for Loop4Vrs {
    fn default() -> Self {
        Loop4Vrs {
            three: Loop3Vrs::default(),
            sensor_in: vrs::<Sensor, 12>(&POSE_AND_RATES),
            sensor_out: POSE_AND_RATES.map(|a| vr::<Sensor>(&format!("measured.{a}"))),
        }
    }
}

/// The four FMUs of `QuadrotorLoop.fmu` (sensor, controller, scenario, plant) driven through
/// the C API as fmucontainer's sequential runtime drives them: after initialisation every
/// linked output is read once; then, per step and per FMU in that order, each input set in a
/// call of its own (one value), `fmi2DoStep`, each linked output read in a call of its own.
/// The container's traffic (98 one-value calls and 4 steps per step) without its runtime;
/// returns the scenario's ISE.
pub fn container_loop(fmus: &mut [Inst; 4], v: &Loop4Vrs, steps: usize, h: f64) -> [f64; 3] {
    let [sensor, ctrl, scen, plant] = fmus;
    let two = &v.three.two;
    let (mut y, mut m, mut u, mut rd) = ([0.0; 12], [0.0; 12], [0.0; 8], [0.0; 10]);
    let get = |i: &Inst, vrs: &[u32], out: &mut [f64]| {
        for (r, o) in vrs.iter().zip(out.iter_mut()) {
            i.get(core::slice::from_ref(r), core::slice::from_mut(o));
        }
    };
    let set = |i: &Inst, vrs: &[u32], values: &[f64]| {
        for (r, x) in vrs.iter().zip(values) {
            i.set(core::slice::from_ref(r), core::slice::from_ref(x));
        }
    };
    get(sensor, &v.sensor_out, &mut m);
    get(ctrl, &two.ctrl_out, &mut u);
    get(scen, &v.three.scen_out, &mut rd);
    get(plant, &two.plant_out, &mut y);
    for _ in 0..steps {
        set(sensor, &v.sensor_in, &y);
        sensor.step(h);
        get(sensor, &v.sensor_out, &mut m);
        set(ctrl, &two.ctrl_in[..4], &rd[..4]);
        set(ctrl, &two.ctrl_in[4..], &m);
        ctrl.step(h);
        get(ctrl, &two.ctrl_out, &mut u);
        set(scen, &v.three.scen_in[..6], &y[..6]);
        set(scen, &v.three.scen_in[6..], &u);
        scen.step(h);
        get(scen, &v.three.scen_out, &mut rd);
        set(plant, &two.plant_in[..8], &u);
        set(plant, &two.plant_in[8..], &rd[4..]);
        plant.step(h);
        get(plant, &two.plant_out, &mut y);
    }
    let mut ise = [0.0; 3];
    scen.get(&v.three.ise, &mut ise);
    ise
}

/// The closed-loop samples of the paper run (law `kind`) through quadcore, to replay one
/// FMU's inputs step by step in the single-step benchmarks.
pub struct Recorded {
    pub reference: Vec<Reference>,
    pub plant: Vec<[f64; 12]>,
    pub command: Vec<[f64; 8]>,
    pub disturbance: Vec<[f64; 6]>,
}

pub fn record(kind: i32, steps: usize, h: f64) -> Recorded {
    let params = ControllerParams {
        kind: quadcore::ControllerKind::from_code(kind).expect("kind 1-4"),
        ..Default::default()
    };
    let opt = quadcore::sim::RunOptions {
        h,
        stop: steps as f64 * h,
        zero_velocity: false,
    };
    let run = quadcore::sim::run_paper(params, PlantParams::default(), opt);
    let s = &run.samples;
    Recorded {
        reference: s.iter().map(|s| s.reference).collect(),
        plant: s.iter().map(|s| s.plant).collect(),
        command: s
            .iter()
            .map(|s| {
                let o = &s.output;
                [
                    o.thrust, o.tau[0], o.tau[1], o.tau[2], o.omega[0], o.omega[1], o.omega[2],
                    o.omega[3],
                ]
            })
            .collect(),
        disturbance: s.iter().map(|s| s.disturbance).collect(),
    }
}
