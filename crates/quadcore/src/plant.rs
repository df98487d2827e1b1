//! The paper's Newton–Euler quadrotor model, z up (SPEC §2), integrated by fixed-sub-step RK4.
//!
//! ```text
//! ẍ = (cφ sθ cψ + sφ sψ)·f/m − k1/m·ẋ + d1
//! ÿ = (cφ sθ sψ − sφ cψ)·f/m − k2/m·ẏ + d2
//! z̈ = (cφ cθ)·f/m − g − k3/m·ż + d3          (the paper prints "g − …": a sign slip)
//! φ̈ = θ̇ψ̇(Iy−Iz)/Ix + τx/Ix − k4/Ix·φ̇ + d4    (the paper prints l/Ix·τx: l is in the mixer)
//! θ̈ = φ̇ψ̇(Iz−Ix)/Iy + τy/Iy − k5/Iy·θ̇ + d5
//! ψ̈ = φ̇θ̇(Ix−Iy)/Iz + τz/Iz − k6/Iz·ψ̇ + d6
//! ```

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
            initial: [0.0; 12],
        }
    }
}

impl PlantParams {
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
        for v in self.initial {
            if !v.is_finite() {
                return Err(ParamError::new(
                    "initial state",
                    v,
                    Rule::Range("finite values"),
                ));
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
        let hover = libm::sqrt(p.m * p.g / (4.0 * p.mixer.c_t)).clamp(p.omega_min, p.omega_max);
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

    /// The time derivative of the state for the held input.
    pub fn derivative(&self, s: &State) -> State {
        let p = &self.params;
        let (ix, iy, iz) = (p.inertia[0], p.inertia[1], p.inertia[2]);
        let k = &p.drag;
        let d = &self.input.disturbance;
        let mut ds = State::zeros();
        let ft = match p.input_mode {
            InputMode::ForceTorque => Vector4::from(self.input.force_torque),
            InputMode::RotorSpeed => {
                let mut w2 = Vector4::zeros();
                for i in 0..4 {
                    let cmd = self.input.omega[i].clamp(p.omega_min, p.omega_max);
                    let w = s[12 + i];
                    ds[12 + i] = if p.motor_tau > 0.0 {
                        (cmd - w) / p.motor_tau
                    } else {
                        0.0
                    };
                    let w_eff = if p.motor_tau > 0.0 { w } else { cmd };
                    w2[i] = w_eff * w_eff;
                }
                p.mixer.forces(&w2)
            }
        };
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

    /// Advance by `h` with the held input: `ceil(h/max_substep)` classical RK4 steps.
    pub fn step(&mut self, h: f64) {
        let n = libm::ceil(h / self.params.max_substep).max(1.0);
        let dt = h / n;
        let mut s = self.state;
        for _ in 0..(n as u64) {
            let k1 = self.derivative(&s);
            let k2 = self.derivative(&(s + k1 * (0.5 * dt)));
            let k3 = self.derivative(&(s + k2 * (0.5 * dt)));
            let k4 = self.derivative(&(s + k3 * dt));
            s += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        }
        self.state = s;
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
            p.step(1e-3);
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
            p.step(1e-3);
        }
        assert!(
            p.outputs().iter().all(|v| v.abs() < 1e-9),
            "{:?}",
            p.outputs()
        );
    }

    #[test]
    fn free_fall_matches_the_analytic_solution() {
        // f = 0, only z-drag: ż' = −g − (k3/m)ż → ż = −(g/c)(1 − e^(−ct)), c = k3/m,
        // z = −(g/c)t + (g/c²)(1 − e^(−ct)).
        let mut p = Plant::default();
        let c = 0.012 / 2.0;
        let g = 9.81;
        for _ in 0..2000 {
            p.step(1e-3);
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
            p.step(0.1);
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
