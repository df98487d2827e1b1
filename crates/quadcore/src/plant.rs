//! The paper's Newton–Euler quadrotor model, z up (design §2), integrated by fixed-sub-step RK4.
//!
//! ```text
//! ẍ = (cφ sθ cψ + sφ sψ)·f/m − k1/m·ẋ + d1
//! ÿ = (cφ sθ sψ − sφ cψ)·f/m − k2/m·ẏ + d2
//! z̈ = (cφ cθ)·f/m − g − k3/m·ż + d3          (the paper prints "g − …": a sign slip)
//! φ̈ = θ̇ψ̇(Iy−Iz)/Ix + τx/Ix − k4/Ix·φ̇ + d4    (the paper prints l/Ix·τx: l is in the mixer)
//! θ̈ = φ̇ψ̇(Iz−Ix)/Iy + τy/Iy − k5/Iy·θ̇ + d5
//! ψ̈ = φ̇θ̇(Ix−Iy)/Iz + τz/Iz − k6/Iz·ψ̇ + d6
//! ```
//!
//! In rotor-speed mode the first-order motor lag `ϖ̇ = (ϖ_cmd − ϖ)/τ` is solved exactly over
//! each sub-step (the command is held), and the rigid body's RK4 stages use the exact rotor
//! speeds at their times: no step-size limit however short `τ` is.
//!
//! A step needs `ceil(h/max_substep)` sub-steps; more than `max_substeps` is refused
//! ([`SubstepLimit`]), so one step costs bounded time whatever `h` and `max_substep` are.

use crate::error::{non_negative, positive, ParamError, Rule};
use crate::mixer::Mixer;
use nalgebra::{SVector, Vector4};
use serde::{Deserialize, Serialize};

/// Rigid-body state `[x, y, z, φ, θ, ψ, ẋ, ẏ, ż, φ̇, θ̇, ψ̇]` plus the four rotor speeds.
pub type State = SVector<f64, 16>;

/// What drives the plant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum InputMode {
    /// Total thrust and body torques `(f, τx, τy, τz)` directly (the paper's simulation). Default.
    ForceTorque,
    /// Four rotor speeds through the mixer, with speed limits and optional first-order lag.
    RotorSpeed,
}

impl InputMode {
    /// FMU code: 1 = force/torque, 2 = rotor speeds.
    pub fn code(self) -> i32 {
        match self {
            InputMode::ForceTorque => 1,
            InputMode::RotorSpeed => 2,
        }
    }
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            1 => Some(InputMode::ForceTorque),
            2 => Some(InputMode::RotorSpeed),
            _ => None,
        }
    }
}

/// Physical parameters (defaults: paper Table 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantParams {
    /// Mass, kg.
    pub m: f64,
    /// Gravity, m/s².
    pub g: f64,
    /// Inertias `Ix, Iy, Iz`, kg·m².
    pub inertia: [f64; 3],
    /// Drag coefficients `k1..k6` (N·s/m for 1–3, N·m·s/rad for 4–6).
    pub drag: [f64; 6],
    /// Arm length and rotor coefficients.
    pub mixer: Mixer,
    pub input_mode: InputMode,
    /// Rotor speed limits, rad/s.
    pub omega_min: f64,
    pub omega_max: f64,
    /// Motor time constant, s (0 = no lag).
    pub motor_tau: f64,
    /// Largest RK4 sub-step, s: a communication step `h` is split into `ceil(h/max_substep)`
    /// equal RK4 steps.
    pub max_substep: f64,
    /// Most sub-steps one step may take (1 ..= [`MAX_SUBSTEPS_LIMIT`]): a step needing more
    /// is refused, so its cost is bounded.
    pub max_substeps: i32,
    /// Initial `[x, y, z, φ, θ, ψ, ẋ, ẏ, ż, φ̇, θ̇, ψ̇]`.
    pub initial: [f64; 12],
}

impl Default for PlantParams {
    fn default() -> Self {
        Self {
            m: 2.0,
            g: 9.81,
            inertia: [1.25, 1.25, 2.5],
            drag: [0.012, 0.012, 0.012, 0.011, 0.011, 0.011],
            mixer: Mixer::default(),
            input_mode: InputMode::ForceTorque,
            omega_min: 0.0,
            omega_max: 1500.0,
            motor_tau: 0.0,
            max_substep: 1e-3,
            max_substeps: 100_000,
            initial: [0.0; 12],
        }
    }
}

/// The largest `max_substeps` accepted: about 0.1 s of RK4 on one desktop core (so a step
/// stays well under 1 s on a loaded machine).
pub const MAX_SUBSTEPS_LIMIT: i32 = 250_000;

/// The names of the initial-state parameters, in state order (the FMU's `init.*`).
pub const INITIAL_NAMES: [&str; 12] = [
    "init.x",
    "init.y",
    "init.z",
    "init.phi",
    "init.theta",
    "init.psi",
    "init.vx",
    "init.vy",
    "init.vz",
    "init.phi_dot",
    "init.theta_dot",
    "init.psi_dot",
];

/// A step the plant refuses: it needs more than `max_substeps` sub-steps (or `h` is not a
/// positive finite number).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SubstepLimit {
    /// The step asked for, s.
    pub h: f64,
    /// `ceil(h/max_substep)` (may be infinite or NaN).
    pub needed: f64,
    /// The limit in force.
    pub max_substeps: i32,
}

impl core::fmt::Display for SubstepLimit {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "a step of h = {} s needs {} RK4 sub-steps of at most max_substep, more than \
             max_substeps = {}: take a smaller communication step or raise max_substep",
            self.h, self.needed, self.max_substeps
        )
    }
}

impl PlantParams {
    /// The rotor speed that holds the vehicle's weight, `sqrt(m·g/(4·C_T))`, clamped to
    /// `[omega_min, omega_max]`.
    pub fn hover_speed(&self) -> f64 {
        libm::sqrt(self.m * self.g / (4.0 * self.mixer.c_t)).clamp(self.omega_min, self.omega_max)
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        positive("m", self.m)?;
        non_negative("g", self.g)?;
        positive("Ix", self.inertia[0])?;
        positive("Iy", self.inertia[1])?;
        positive("Iz", self.inertia[2])?;
        const K: [&str; 6] = ["k1", "k2", "k3", "k4", "k5", "k6"];
        for (k, v) in K.iter().zip(self.drag) {
            non_negative(k, v)?;
        }
        positive("l", self.mixer.l)?;
        positive("C_T", self.mixer.c_t)?;
        positive("C_M", self.mixer.c_m)?;
        non_negative("omega_min", self.omega_min)?;
        positive("omega_max", self.omega_max)?;
        if self.omega_min >= self.omega_max {
            return Err(ParamError::new(
                "omega_min",
                self.omega_min,
                Rule::Ordered("omega_min < omega_max"),
            ));
        }
        non_negative("motor_tau", self.motor_tau)?;
        positive("max_substep", self.max_substep)?;
        if !(1..=MAX_SUBSTEPS_LIMIT).contains(&self.max_substeps) {
            return Err(ParamError::new(
                "max_substeps",
                f64::from(self.max_substeps),
                Rule::Range("[1, 250000]"),
            ));
        }
        for (name, v) in INITIAL_NAMES.iter().zip(self.initial) {
            if !v.is_finite() {
                return Err(ParamError::new(name, v, Rule::Range("finite values")));
            }
        }
        Ok(())
    }
}

/// Inputs held constant over a communication step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PlantInput {
    /// `[f, τx, τy, τz]` (force/torque mode).
    pub force_torque: [f64; 4],
    /// Commanded rotor speeds (rotor-speed mode), rad/s.
    pub omega: [f64; 4],
    /// Disturbance accelerations `d1..d6`.
    pub disturbance: [f64; 6],
}

impl PlantInput {
    /// The inputs that hold `params`' vehicle in hover when it is level and at rest: thrust
    /// `m·g` and no torques, the four rotor commands at [`PlantParams::hover_speed`], no
    /// disturbance.
    pub fn hover(params: &PlantParams) -> Self {
        Self {
            force_torque: [params.m * params.g, 0.0, 0.0, 0.0],
            omega: [params.hover_speed(); 4],
            disturbance: [0.0; 6],
        }
    }
}

/// The plant: parameters, state and the inputs of the current step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    pub params: PlantParams,
    pub state: State,
    pub input: PlantInput,
}

impl Default for Plant {
    fn default() -> Self {
        Self::new(PlantParams::default())
    }
}

impl Plant {
    /// A plant at `params.initial`, rotors at hover speed (so rotor mode with lag starts calm).
    pub fn new(params: PlantParams) -> Self {
        let mut p = Self {
            params,
            state: State::zeros(),
            input: PlantInput::default(),
        };
        p.reset_state();
        p
    }

    /// Put the state back to `params.initial`.
    pub fn reset_state(&mut self) {
        let p = &self.params;
        let mut s = State::zeros();
        for (i, v) in p.initial.iter().enumerate() {
            s[i] = *v;
        }
        let hover = p.hover_speed();
        for i in 12..16 {
            s[i] = hover;
        }
        self.state = s;
    }

    /// Pose and rates `[x, y, z, φ, θ, ψ, ẋ, ẏ, ż, φ̇, θ̇, ψ̇]`.
    pub fn outputs(&self) -> [f64; 12] {
        let mut o = [0.0; 12];
        o.copy_from_slice(&self.state.as_slice()[..12]);
        o
    }

    /// The time derivative of the state for the held input (rotor speeds from the state when
    /// there is a motor lag).
    pub fn derivative(&self, s: &State) -> State {
        let p = &self.params;
        match p.input_mode {
            InputMode::ForceTorque => {
                self.body_derivative(s, &Vector4::from(self.input.force_torque))
            }
            InputMode::RotorSpeed => {
                let cmd = self.rotor_command();
                let lag = p.motor_tau > 0.0;
                let w = if lag {
                    Vector4::new(s[12], s[13], s[14], s[15])
                } else {
                    cmd
                };
                let mut ds = self.body_derivative(s, &self.rotor_forces(&w));
                if lag {
                    for i in 0..4 {
                        ds[12 + i] = (cmd[i] - s[12 + i]) / p.motor_tau;
                    }
                }
                ds
            }
        }
    }

    /// The commanded rotor speeds, clamped to `[omega_min, omega_max]`.
    fn rotor_command(&self) -> Vector4<f64> {
        let p = &self.params;
        Vector4::from(self.input.omega.map(|w| w.clamp(p.omega_min, p.omega_max)))
    }

    /// `[f, τx, τy, τz]` from rotor speeds `w`.
    fn rotor_forces(&self, w: &Vector4<f64>) -> Vector4<f64> {
        self.params.mixer.forces(&w.component_mul(w))
    }

    /// The rigid body's derivative for thrust and torques `ft` (rotor components 0).
    fn body_derivative(&self, s: &State, ft: &Vector4<f64>) -> State {
        let p = &self.params;
        let (ix, iy, iz) = (p.inertia[0], p.inertia[1], p.inertia[2]);
        let k = &p.drag;
        let d = &self.input.disturbance;
        let mut ds = State::zeros();
        let (f, tx, ty, tz) = (ft[0], ft[1], ft[2], ft[3]);
        let (sphi, cphi) = libm::sincos(s[3]);
        let (sth, cth) = libm::sincos(s[4]);
        let (spsi, cpsi) = libm::sincos(s[5]);
        let (vx, vy, vz, wp, wt, ws) = (s[6], s[7], s[8], s[9], s[10], s[11]);
        for i in 0..6 {
            ds[i] = s[6 + i];
        }
        ds[6] = (cphi * sth * cpsi + sphi * spsi) * f / p.m - k[0] / p.m * vx + d[0];
        ds[7] = (cphi * sth * spsi - sphi * cpsi) * f / p.m - k[1] / p.m * vy + d[1];
        ds[8] = cphi * cth * f / p.m - p.g - k[2] / p.m * vz + d[2];
        ds[9] = wt * ws * (iy - iz) / ix + tx / ix - k[3] / ix * wp + d[3];
        ds[10] = wp * ws * (iz - ix) / iy + ty / iy - k[4] / iy * wt + d[4];
        ds[11] = wp * wt * (ix - iy) / iz + tz / iz - k[5] / iz * ws + d[5];
        ds
    }

    /// The number of sub-steps a step `h` takes, or why it is refused.
    pub fn substeps(&self, h: f64) -> Result<u32, SubstepLimit> {
        let max = self.params.max_substeps;
        let needed = libm::ceil(h / self.params.max_substep).max(1.0);
        let refuse = SubstepLimit {
            h,
            needed,
            max_substeps: max,
        };
        // NaN and infinity fail the comparison too.
        if h > 0.0 && h.is_finite() && needed <= f64::from(max.max(1)) {
            Ok(needed as u32)
        } else {
            Err(refuse)
        }
    }

    /// Advance by `h` with the held input: `ceil(h/max_substep)` classical RK4 steps, at most
    /// `max_substeps` (else nothing changes and the step is refused). In rotor-speed mode with
    /// a motor lag the rotor speeds follow the lag's exact solution and the RK4 stages of the
    /// rigid body use them at the stage times.
    pub fn step(&mut self, h: f64) -> Result<(), SubstepLimit> {
        let n = self.substeps(h)?;
        let dt = h / f64::from(n);
        let p = &self.params;
        let mut s = self.state;
        match p.input_mode {
            InputMode::RotorSpeed if p.motor_tau > 0.0 => {
                let cmd = self.rotor_command();
                let decay_half = libm::exp(-0.5 * dt / p.motor_tau);
                let decay = decay_half * decay_half;
                for _ in 0..n {
                    let w0 = Vector4::new(s[12], s[13], s[14], s[15]);
                    let w_half = cmd + (w0 - cmd) * decay_half;
                    let w1 = cmd + (w0 - cmd) * decay;
                    let (f0, f_half, f1) = (
                        self.rotor_forces(&w0),
                        self.rotor_forces(&w_half),
                        self.rotor_forces(&w1),
                    );
                    let k1 = self.body_derivative(&s, &f0);
                    let k2 = self.body_derivative(&(s + k1 * (0.5 * dt)), &f_half);
                    let k3 = self.body_derivative(&(s + k2 * (0.5 * dt)), &f_half);
                    let k4 = self.body_derivative(&(s + k3 * dt), &f1);
                    s += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
                    for i in 0..4 {
                        s[12 + i] = w1[i];
                    }
                }
            }
            _ => {
                let ft = match p.input_mode {
                    InputMode::ForceTorque => Vector4::from(self.input.force_torque),
                    InputMode::RotorSpeed => self.rotor_forces(&self.rotor_command()),
                };
                for _ in 0..n {
                    let k1 = self.body_derivative(&s, &ft);
                    let k2 = self.body_derivative(&(s + k1 * (0.5 * dt)), &ft);
                    let k3 = self.body_derivative(&(s + k2 * (0.5 * dt)), &ft);
                    let k4 = self.body_derivative(&(s + k3 * dt), &ft);
                    s += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
                }
            }
        }
        self.state = s;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hover_is_an_equilibrium() {
        let mut p = Plant::default();
        p.input.force_torque = [2.0 * 9.81, 0.0, 0.0, 0.0];
        for _ in 0..10_000 {
            assert_eq!(p.step(1e-3), Ok(()));
        }
        assert!(
            p.outputs().iter().all(|v| v.abs() < 1e-12),
            "{:?}",
            p.outputs()
        );
    }

    #[test]
    fn hover_in_rotor_mode_with_lag() {
        let par = PlantParams {
            input_mode: InputMode::RotorSpeed,
            motor_tau: 0.02,
            ..Default::default()
        };
        let mut p = Plant::new(par);
        let hover = (2.0 * 9.81 / (4.0 * 8e-6f64)).sqrt();
        p.input.omega = [hover; 4];
        for _ in 0..2000 {
            assert_eq!(p.step(1e-3), Ok(()));
        }
        assert!(
            p.outputs().iter().all(|v| v.abs() < 1e-9),
            "{:?}",
            p.outputs()
        );
    }

    #[test]
    fn hover_inputs_hold_the_vehicle_in_both_input_modes() {
        for mode in [InputMode::ForceTorque, InputMode::RotorSpeed] {
            let par = PlantParams {
                input_mode: mode,
                m: 1.3,
                motor_tau: 0.01,
                ..Default::default()
            };
            let mut p = Plant::new(par);
            p.input = PlantInput::hover(&par);
            assert_eq!(p.input.force_torque[0], 1.3 * 9.81);
            for _ in 0..5000 {
                assert_eq!(p.step(1e-3), Ok(()));
            }
            assert!(
                p.outputs().iter().all(|v| v.abs() < 1e-9),
                "{mode:?}: {:?}",
                p.outputs()
            );
        }
    }

    #[test]
    fn free_fall_matches_the_analytic_solution() {
        // f = 0, only z-drag: ż' = −g − (k3/m)ż → ż = −(g/c)(1 − e^(−ct)), c = k3/m,
        // z = −(g/c)t + (g/c²)(1 − e^(−ct)).
        let mut p = Plant::default();
        let c = 0.012 / 2.0;
        let g = 9.81;
        for _ in 0..2000 {
            assert_eq!(p.step(1e-3), Ok(()));
        }
        let t: f64 = 2.0;
        let z = -(g / c) * t + g / (c * c) * (1.0 - (-c * t).exp());
        let vz = -(g / c) * (1.0 - (-c * t).exp());
        assert!((p.state[2] - z).abs() < 1e-9, "{} vs {z}", p.state[2]);
        assert!((p.state[8] - vz).abs() < 1e-10);
    }

    fn tumbling(substep: f64) -> State {
        let mut par = PlantParams {
            max_substep: substep,
            ..Default::default()
        };
        par.initial[9] = 1.0; // φ̇
        par.initial[10] = -0.7; // θ̇
        par.initial[11] = 2.0; // ψ̇
        let mut p = Plant::new(par);
        p.input.force_torque = [25.0, 0.3, -0.2, 0.4];
        p.input.disturbance = [0.1, 0.0, 0.0, 0.2, 0.0, 0.0];
        for _ in 0..20 {
            assert_eq!(p.step(0.1), Ok(()));
        }
        p.state
    }

    #[test]
    fn rk4_error_falls_sixteen_fold_when_the_substep_halves() {
        let reference = tumbling(0.1 / 64.0);
        let e1 = (tumbling(0.1 / 4.0) - reference).norm();
        let e2 = (tumbling(0.1 / 8.0) - reference).norm();
        let ratio = e1 / e2;
        assert!(
            ratio > 13.0 && ratio < 19.0,
            "ratio {ratio} (e1 {e1}, e2 {e2})"
        );
    }

    /// Regression: with `motor_tau = 1e-4` at the default 1 ms sub-step, explicit RK4 on the lag
    /// diverged (rotor_1 ≈ −2.7e124 after 50 steps). The lag is now solved exactly.
    #[test]
    fn stiff_motor_lag_follows_the_exact_solution() {
        let par = PlantParams {
            input_mode: InputMode::RotorSpeed,
            motor_tau: 1e-4,
            ..Default::default()
        };
        let mut p = Plant::new(par);
        let w0 = p.state[12];
        let cmd = [w0 + 100.0, w0 - 50.0, w0, 1400.0];
        p.input.omega = cmd;
        assert_eq!(p.step(1e-3), Ok(()));
        let exact = cmd[0] + (w0 - cmd[0]) * (-10.0f64).exp();
        assert!(
            (p.state[12] - exact).abs() < 1e-9 * exact,
            "{} vs {exact}",
            p.state[12]
        );
        for _ in 0..49 {
            assert_eq!(p.step(1e-3), Ok(()));
        }
        for (i, w) in cmd.iter().enumerate() {
            assert!((p.state[12 + i] - w).abs() < 1e-6, "{:?}", p.state);
        }
        assert!(p.state.iter().all(|v| v.is_finite()));
    }

    /// The split (exact lag, RK4 body) agrees with a fine explicit RK4 of the whole system.
    #[test]
    fn motor_lag_integration_matches_a_fine_reference() {
        let par = PlantParams {
            input_mode: InputMode::RotorSpeed,
            motor_tau: 0.02,
            ..Default::default()
        };
        let mut fast = Plant::new(par);
        let mut fine = fast.clone();
        for k in 0..400 {
            let w = 1100.0 + 100.0 * libm::sin(k as f64 * 0.05);
            let cmd = [w, 1105.0, 2.0 * 1100.0 - w, 1095.0];
            fast.input.omega = cmd;
            fine.input.omega = cmd;
            assert_eq!(fast.step(1e-3), Ok(()));
            // Explicit RK4 of the full state at 1 µs.
            let dt = 1e-6;
            let mut s = fine.state;
            for _ in 0..1000 {
                let k1 = fine.derivative(&s);
                let k2 = fine.derivative(&(s + k1 * (0.5 * dt)));
                let k3 = fine.derivative(&(s + k2 * (0.5 * dt)));
                let k4 = fine.derivative(&(s + k3 * dt));
                s += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
            }
            fine.state = s;
        }
        let err = (fast.state - fine.state).norm();
        assert!(err < 1e-6, "{err}: {:?} vs {:?}", fast.state, fine.state);
        assert!(fine.state[3].abs() > 1e-3, "the test must move the vehicle");
    }

    /// Regression: a step needing ceil(h/max_substep) > max_substeps sub-steps is refused at
    /// once and changes nothing (h = 1e9 s ran about a day).
    #[test]
    fn too_many_substeps_are_refused() {
        let mut p = Plant::default();
        p.input.force_torque = [30.0, 0.0, 0.0, 0.0];
        let before = p.state;
        let e = p.step(1e9).unwrap_err();
        assert_eq!(e.needed, 1e12);
        assert_eq!(e.max_substeps, 100_000);
        assert_eq!(p.state, before);
        for h in [f64::NAN, f64::INFINITY, 0.0, -1.0] {
            assert!(p.step(h).is_err(), "{h}");
        }
        p.params.max_substep = 5e-324;
        assert!(p.step(1e-3).is_err());
        p.params.max_substep = 1e-3;
        assert_eq!(p.substeps(100.0), Ok(100_000));
        assert!(p.substeps(100.001).is_err());
        p.params.max_substeps = 0;
        assert_eq!(p.params.validate().unwrap_err().name, "max_substeps");
        p.params.max_substeps = MAX_SUBSTEPS_LIMIT + 1;
        assert_eq!(p.params.validate().unwrap_err().name, "max_substeps");
    }

    #[test]
    fn validation_names_the_parameter() {
        let mut par = PlantParams::default();
        par.inertia[1] = -1.0;
        assert_eq!(par.validate().unwrap_err().name, "Iy");
        let par = PlantParams {
            omega_min: 2000.0,
            ..Default::default()
        };
        assert_eq!(par.validate().unwrap_err().name, "omega_min");
    }
}
