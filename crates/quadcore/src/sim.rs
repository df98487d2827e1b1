//! Pure-Rust closed loop: controller + plant at a fixed communication step, in the ordering an
//! FMI master that respects dependencies uses (design §6): at `t_k = k·h` read the plant's outputs,
//! compute the controller's command from the reference and those outputs, hold the command and
//! the disturbance `d(t_k)` over `[t_k, t_k + h)`, step the plant, then step the controller.

use crate::controller::{Controller, ControllerParams, Measurement, Output, Reference};
use crate::plant::{Plant, PlantParams};
use crate::scenario;

/// Options of a run.
#[derive(Clone, Copy, Debug)]
pub struct RunOptions {
    /// Communication step, s.
    pub h: f64,
    /// Stop time, s (the run has [`scenario::number_of_steps`] steps).
    pub stop: f64,
    /// Feed the controller zero velocities and rates (the "sensorless" check).
    pub zero_velocity: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            h: 1e-3,
            stop: scenario::HORIZON,
            zero_velocity: false,
        }
    }
}

/// One logged sample (values at `t`, before the step).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub reference: Reference,
    /// Plant outputs `[x, y, z, φ, θ, ψ, ẋ, ẏ, ż, φ̇, θ̇, ψ̇]`.
    pub plant: [f64; 12],
    pub disturbance: [f64; 6],
    pub output: Output,
}

/// A finished run.
#[derive(Clone, Debug)]
pub struct RunResult {
    pub samples: Vec<Sample>,
    /// `∫e² dt` of x, y, z against the raw reference (rectangle rule over the samples).
    pub ise: [f64; 3],
}

impl RunResult {
    /// RMS position error per axis over the samples with `t ∈ [t0, t1]`.
    pub fn rms(&self, t0: f64, t1: f64) -> [f64; 3] {
        let mut acc = [0.0; 3];
        let mut n = 0usize;
        for s in self.samples.iter().filter(|s| s.t >= t0 && s.t <= t1) {
            for (i, a) in acc.iter_mut().enumerate() {
                let e = s.reference.pos[i] - s.plant[i];
                *a += e * e;
            }
            n += 1;
        }
        acc.map(|a| (a / n.max(1) as f64).sqrt())
    }

    /// design §9 torque chatter: the mean over samples with `t ≥ t0` (after the first of them) of
    /// `|Δτx| + |Δτy| + |Δτz|` between consecutive samples, N·m per step.
    pub fn chatter(&self, t0: f64) -> f64 {
        let late: Vec<_> = self.samples.iter().filter(|s| s.t >= t0).collect();
        let sum: f64 = late
            .windows(2)
            .map(|w| {
                (0..3)
                    .map(|i| (w[1].output.tau[i] - w[0].output.tau[i]).abs())
                    .sum::<f64>()
            })
            .sum();
        sum / late.len().saturating_sub(1).max(1) as f64
    }

    /// Largest `|e|` of any axis.
    pub fn max_abs_error(&self) -> f64 {
        self.samples
            .iter()
            .flat_map(|s| (0..3).map(move |i| (s.reference.pos[i] - s.plant[i]).abs()))
            .fold(0.0, f64::max)
    }
}

/// Run the paper scenario.
pub fn run_paper(c: ControllerParams, p: PlantParams, opt: RunOptions) -> RunResult {
    run(
        c,
        p,
        opt,
        scenario::paper_reference,
        scenario::paper_disturbance,
    )
}

/// Run any reference and disturbance.
pub fn run(
    c: ControllerParams,
    p: PlantParams,
    opt: RunOptions,
    reference: impl Fn(f64) -> Reference,
    disturbance: impl Fn(f64) -> [f64; 6],
) -> RunResult {
    let mut ctrl = Controller::new(c);
    let mut plant = Plant::new(p);
    let n = scenario::number_of_steps(opt.stop, opt.h);
    let mut samples = Vec::with_capacity(n);
    let mut ise = [0.0; 3];
    for k in 0..n {
        let t = k as f64 * opt.h;
        let y = plant.outputs();
        let mut m = Measurement::from_plant(&y);
        if opt.zero_velocity {
            m.vel = [0.0; 3];
            m.rate = [0.0; 3];
        }
        let r = reference(t);
        let o = ctrl.output(&r, &m);
        let d = disturbance(t);
        plant.input.force_torque = [o.thrust, o.tau[0], o.tau[1], o.tau[2]];
        plant.input.omega = o.omega;
        plant.input.disturbance = d;
        for (i, acc) in ise.iter_mut().enumerate() {
            let e = r.pos[i] - y[i];
            *acc += e * e * opt.h;
        }
        samples.push(Sample {
            t,
            reference: r,
            plant: y,
            disturbance: d,
            output: o,
        });
        if plant.step(opt.h).is_err() {
            break; // more sub-steps than max_substeps: the run ends here
        }
        ctrl.advance(&r, &m, &o, opt.h);
    }
    RunResult { samples, ise }
}
