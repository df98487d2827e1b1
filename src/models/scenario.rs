//! `QuadrotorScenario`: the named scenarios' reference and disturbance profiles, and online
//! tracking/control metrics, as an FMI 2.0 co-simulation model (design §8), so a closed loop
//! scenario → controller ↔ plant runs in any FMI tool.
//!
//! No direct feedthrough. After `fmi2DoStep(t, h)` (and before the first step, at the start
//! time) the outputs are the reference and disturbance at the communication point `t + h`, and
//! the metrics over the samples taken so far. `fmi2DoStep(t_k, h)` takes the sample at `t_k`: the
//! reference at `t_k` against the pose input and the command (and rotor speed) inputs held at `t_k`
//! ([`quadcore::scenario::OnlineMetrics`]).

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use crate::fmi::model::{Dependencies, Documentation, Model, ModelError, Variability, Variable};
use fmi23_export::table::{Table, Variables};
use fmi23_export::{boolean, input, integer, real};
use quadcore::controller::Reference;
use quadcore::scenario::{MetricWindows, OnlineMetrics, Profile, Scenario as Kind};

/// The scenario model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Scenario {
    /// `scenario` as set (validated at `apply_parameters`).
    code: i32,
    /// `seed` as set: the `random` scenario's draw.
    seed: i32,
    /// The scenario of `code` with the draw of `seed` (made at `apply_parameters`).
    profile: Profile,
    /// Output the scenario's disturbance profile (else zeros).
    disturbance: bool,
    /// Multiplies the disturbance profile.
    gain: f64,
    windows: MetricWindows,
    /// The communication point the outputs refer to.
    time: f64,
    /// Inputs: pose `[x, y, z, φ, θ, ψ]`, command `[f, τx, τy, τz]` and the commanded rotor
    /// speeds `[ϖ1..ϖ4]`.
    pose: [f64; 6],
    command: [f64; 4],
    omega: [f64; 4],
    metrics: OnlineMetrics,
    /// Outputs at `time`.
    reference: Reference,
    d: [f64; 6],
    /// `(t, profile.reference(t))` as [`Scenario::refresh`] last computed it (`t` as bits), so
    /// that the step from `t` samples the reference without computing it a second time. Not
    /// part of the FMU state: a restored or deserialized instance computes it anew.
    #[serde(skip)]
    memo: Option<(u64, Reference)>,
}

impl Default for Scenario {
    fn default() -> Self {
        let profile = Profile::default();
        let mut s = Self {
            code: profile.kind.code(),
            seed: profile.random.seed,
            profile,
            disturbance: true,
            gain: 1.0,
            windows: MetricWindows::default(),
            time: 0.0,
            pose: [0.0; 6],
            command: [0.0; 4],
            omega: [0.0; 4],
            metrics: OnlineMetrics::default(),
            reference: Reference::default(),
            d: [0.0; 6],
            memo: None,
        };
        s.refresh();
        s
    }
}

impl Scenario {
    /// Reference and disturbance at `self.time`.
    fn refresh(&mut self) {
        self.reference = self.profile.reference(self.time);
        self.memo = Some((self.time.to_bits(), self.reference));
        self.d = if self.disturbance {
            self.profile.disturbance(self.time).map(|d| self.gain * d)
        } else {
            [0.0; 6]
        };
    }

    /// The `stop_time` calculated parameter: the default stop time of the scenario as set.
    fn stop_time(&self) -> f64 {
        Kind::from_code(self.code).map_or(quadcore::scenario::HORIZON, Kind::stop)
    }
}

#[rustfmt::skip]
fn table() -> Variables<Scenario> {
    let mut t = Table::<Scenario>::default();
    // Inputs: the plant's pose and the controller's command, sampled at each fmi2DoStep.
    input!(t, "x", "m", "plant position x"; pose[0]);
    input!(t, "y", "m", "plant position y"; pose[1]);
    input!(t, "z", "m", "plant position z (up)"; pose[2]);
    input!(t, "phi", "rad", "plant roll"; pose[3]);
    input!(t, "theta", "rad", "plant pitch"; pose[4]);
    input!(t, "psi", "rad", "plant yaw"; pose[5]);
    input!(t, "thrust", "N", "controller thrust command (for peak_thrust)"; command[0]);
    input!(t, "tau_x", "N.m", "controller roll torque (for chatter)"; command[1]);
    input!(t, "tau_y", "N.m", "controller pitch torque (for chatter)"; command[2]);
    input!(t, "tau_z", "N.m", "controller yaw torque (for chatter)"; command[3]);
    input!(t, "omega_1", "rad/s", "controller rotor 1 speed command (for rotor_jitter)"; omega[0]);
    input!(t, "omega_2", "rad/s", "controller rotor 2 speed command (for rotor_jitter)"; omega[1]);
    input!(t, "omega_3", "rad/s", "controller rotor 3 speed command (for rotor_jitter)"; omega[2]);
    input!(t, "omega_4", "rad/s", "controller rotor 4 speed command (for rotor_jitter)"; omega[3]);
    // Outputs at the communication point: functions of time only (the start time in
    // Initialization Mode: the independent variable, implicit in the XML); the metrics are 0
    // until the first step.
    let reference = Dependencies { step: &[], init: &[&["scenario", "seed"]] };
    let disturbance = Dependencies { step: &[], init: &[&["scenario", "disturbance", "disturbance_gain"]] };
    let none = Dependencies::NONE;
    t.output("x_ref", Some("m"), "reference x at the communication point", reference, |m| m.reference.pos[0]);
    t.output("y_ref", Some("m"), "reference y at the communication point", reference, |m| m.reference.pos[1]);
    t.output("z_ref", Some("m"), "reference z (up) at the communication point", reference, |m| m.reference.pos[2]);
    t.output("psi_ref", Some("rad"), "reference yaw at the communication point", reference, |m| m.reference.psi);
    t.output("d_x", Some("m/s2"), "disturbance acceleration d1 on x (disturbance_gain times the profile; 0 if disturbance is false)", disturbance, |m| m.d[0]);
    t.output("d_y", Some("m/s2"), "disturbance acceleration d2 on y", disturbance, |m| m.d[1]);
    t.output("d_z", Some("m/s2"), "disturbance acceleration d3 on z", disturbance, |m| m.d[2]);
    t.output("d_phi", Some("rad/s2"), "disturbance acceleration d4 on roll", disturbance, |m| m.d[3]);
    t.output("d_theta", Some("rad/s2"), "disturbance acceleration d5 on pitch", disturbance, |m| m.d[4]);
    t.output("d_psi", Some("rad/s2"), "disturbance acceleration d6 on yaw", disturbance, |m| m.d[5]);
    // Metrics over the steps done (each fmi2DoStep(t_k, h) samples the inputs held at t_k).
    t.output("ise.x", Some("m2.s"), "sum over the steps of e_x^2 h, e = reference(t_k) - x (rectangle rule)", none, |m| m.metrics.ise[0]);
    t.output("ise.y", Some("m2.s"), "sum over the steps of e_y^2 h", none, |m| m.metrics.ise[1]);
    t.output("ise.z", Some("m2.s"), "sum over the steps of e_z^2 h", none, |m| m.metrics.ise[2]);
    t.output("chatter", Some("N.m"), "mean over the steps k >= 1 with t_k >= chatter_start of |dtau_x| + |dtau_y| + |dtau_z| between consecutive steps (0 before any)", none, |m| m.metrics.chatter());
    t.output("peak_tilt", Some("rad"), "max over the steps of acos(cos(phi) cos(theta))", none, |m| m.metrics.peak_tilt);
    t.output("max_error", Some("m"), "max over the steps and x, y, z of |e|", none, |m| m.metrics.max_error);
    t.output("rms.x", Some("m"), "sqrt(mean e_x^2) over the steps with t_k >= rms_start (0 before any)", none, |m| m.metrics.rms()[0]);
    t.output("rms.y", Some("m"), "sqrt(mean e_y^2) over the steps with t_k >= rms_start", none, |m| m.metrics.rms()[1]);
    t.output("rms.z", Some("m"), "sqrt(mean e_z^2) over the steps with t_k >= rms_start", none, |m| m.metrics.rms()[2]);
    t.output("peak_thrust", Some("N"), "max over the steps of the thrust input (0 before any)", none, |m| m.metrics.peak_thrust);
    t.output("rms.norm", Some("m"), "sqrt(mean |e|^2) over the steps with t_k >= rms_start, |e| the position error norm (tuning protocol 2's f1 term; 0 before any)", none, |m| m.metrics.rms_norm());
    t.output("rotor_jitter", Some("rad/s"), "mean over the steps k >= 1 with t_k >= chatter_start of the sum over the rotors of |d omega_i| between consecutive steps (rotor-speed mode's chatter; 0 before any)", none, |m| m.metrics.rotor_jitter());
    // Parameters.
    let fixed = Variability::Fixed;
    integer!(t, "scenario", fixed, "1 paper (helix + paper disturbances), 2 hover at (0, 0, 1), 3 step (0, 0, 0) -> (1, 1, 1) at t = 1 s, 4 figure-eight x = sin(0.5t), y = 0.5 sin(t), z = 1, 5 gusts (hover + eight 1-cosine gusts), 6 random (a smooth trajectory about the hover point drawn from seed)"; code);
    boolean!(t, "disturbance", fixed, "output the scenario's disturbance profile (false: zeros)"; disturbance);
    real!(t, "disturbance_gain", Variability::Tunable, None, "multiplies the disturbance profile"; gain);
    real!(t, "chatter_start", fixed, Some("s"), "start of the chatter window"; windows.chatter_start);
    real!(t, "rms_start", fixed, Some("s"), "start of the RMS window"; windows.rms_start);
    t.calculated_parameter("stop_time", Variability::Fixed, Some("s"), "the scenario's default stop time (paper, figure8 and random 40 s, hover and step 10 s, gusts 20 s); the metrics cover the steps actually done", &[&["scenario"]], |m| m.stop_time());
    // Last, so that the value references of the variables before it stay as they were.
    integer!(t, "seed", fixed, "the random scenario's draw (its 32 bits; xoshiro256** seeded by SplitMix64: the same trajectory on every platform); the other scenarios ignore it"; seed);
    t.finish()
}

impl Model for Scenario {
    const PROVENANCE: fmi23_export::model::Provenance = fmi23_export::provenance!();
    const MODEL_IDENTIFIER: &'static str = "QuadrotorScenario";
    const GUID: &'static str = "{b5d2e8f1-7c4a-4e39-a6b0-2f1d9c3e8a57}";
    const DESCRIPTION: &'static str = "Quadrotor scenario source (reference and disturbance \
        profiles: paper, hover, step, figure-eight, gusts, seeded random trajectories) with online tracking and control \
        metrics (ISE, chatter, peak tilt, RMS)";
    const DOCUMENTATION: Documentation = super::doc::SCENARIO;

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Variables<Scenario>> = OnceLock::new();
        TABLE.get_or_init(table).as_slice()
    }

    fn apply_parameters(&mut self) -> Result<(), ModelError> {
        let kind = Kind::from_code(self.code).ok_or_else(|| ModelError {
            variable: Some("scenario"),
            message: format!(
                "value {} is not 1 (paper), 2 (hover), 3 (step), 4 (figure8), 5 (gusts) or 6 \
                 (random)",
                self.code
            ),
        })?;
        if kind != self.profile.kind || self.seed != self.profile.random.seed {
            self.profile = Profile::new(kind, self.seed);
        }
        self.refresh();
        Ok(())
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        self.refresh();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        let mut next = self.metrics;
        // The reference at `t`: the one the outputs hold when `t` is their time (the master's
        // `t` is the FMU's own `t + h` of the step before, bit for bit), else computed.
        let r = match self.memo {
            Some((bits, r)) if bits == t.to_bits() => r,
            _ => self.profile.reference(t),
        };
        next.sample(
            &self.windows,
            t,
            h,
            &r,
            &self.pose,
            &self.command,
            &self.omega,
        );
        if !next.is_finite() {
            return Err(ModelError {
                variable: None,
                message: format!("the metrics became non-finite in the step from t = {t}"),
            });
        }
        self.metrics = next;
        self.time = t + h;
        self.refresh();
        Ok(())
    }

    fn setup_experiment(&mut self, start_time: f64) {
        self.time = start_time;
    }
}
