//! Linear extended state observer (ESO) with bandwidth parameterisation (design §3).
//!
//! Plant model `η̈ = b0·u + D`, states `ẑ1 ≈ η`, `ẑ2 ≈ η̇`, `ẑ3 ≈ D`. Continuous form, with
//! `ε = y − ẑ1`: `ẑ1′ = ẑ2 + 3ωo·ε`, `ẑ2′ = ẑ3 + b0·u + 3ωo²·ε`, `ẑ3′ = ωo³·ε` (all three
//! observer poles at `−ωo`).

use crate::error::{positive, ParamError, Rule};
use serde::{Deserialize, Serialize};

/// How the observer is discretised.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Discretisation {
    /// The ZOH-discretised "current" observer of Miklosovic, Radke & Gao (2006): the plant model
    /// is discretised exactly under zero-order hold and the poles are placed at `β = e^(−ωo·h)`,
    /// so it is stable for every step `h`. The estimate used at sample k already contains
    /// `y(k)`. **Default.**
    Zoh,
    /// Forward Euler of the continuous observer: a "predictive" estimate (built from samples up to
    /// k − 1). Its triple pole is at `1 − ωo·h`, so it needs `ωo·h < 2`.
    Euler,
}

impl Discretisation {
    /// FMU code: 1 = ZOH, 2 = Euler.
    pub fn code(self) -> i32 {
        match self {
            Discretisation::Zoh => 1,
            Discretisation::Euler => 2,
        }
    }
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            1 => Some(Discretisation::Zoh),
            2 => Some(Discretisation::Euler),
            _ => None,
        }
    }
}

/// ESO parameters of one channel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EsoParams {
    /// `ωo`: observer bandwidth, rad/s.
    pub omega_o: f64,
    /// `b0`: nominal input gain (1/m or 1/I).
    pub b0: f64,
}

impl EsoParams {
    pub fn validate(&self) -> Result<(), ParamError> {
        positive("omega_o", self.omega_o)?;
        positive("b0", self.b0)
    }

    /// Check that discretisation `d` is stable at step `h`.
    pub fn validate_step(&self, d: Discretisation, h: f64) -> Result<(), ParamError> {
        if d == Discretisation::Euler && self.omega_o * h >= 2.0 {
            return Err(ParamError::new(
                "omega_o",
                self.omega_o,
                Rule::EulerStability,
            ));
        }
        Ok(())
    }
}

/// The observer state `ẑ = [ẑ1, ẑ2, ẑ3]` plus the ZOH gains cached for the last step size.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Eso {
    pub z: [f64; 3],
    /// `(h, ωo, L_c)` for which the current-observer gain was last computed.
    cache: (f64, f64, [f64; 3]),
}

/// Current-observer gain `L_c` for poles at `β = e^(−ωo·h)` (Miklosovic et al. 2006):
/// `L_c = [1 − β³, (3/(2h))(1 − β)²(1 + β), (1 − β)³/h²]`.
pub fn zoh_gain(omega_o: f64, h: f64) -> [f64; 3] {
    let b = libm::exp(-omega_o * h);
    let one_b = 1.0 - b;
    [
        1.0 - b * b * b,
        1.5 / h * one_b * one_b * (1.0 + b),
        one_b * one_b * one_b / (h * h),
    ]
}

impl Eso {
    /// Start at `ẑ = [y0, 0, 0]`.
    pub fn at(y0: f64) -> Self {
        Self {
            z: [y0, 0.0, 0.0],
            cache: (0.0, 0.0, [0.0; 3]),
        }
    }

    fn gain(&mut self, omega_o: f64, h: f64) -> [f64; 3] {
        if self.cache.0 != h || self.cache.1 != omega_o {
            self.cache = (h, omega_o, zoh_gain(omega_o, h));
        }
        self.cache.2
    }

    /// The estimate to use at a sample whose measurement is `y`, without changing the state.
    /// ZOH: the corrected `ẑ(k|k) = ẑ(k|k−1) + L_c·(y − ẑ1)`, with the gain of the step that
    /// produced the prediction (before the first step there is no prediction to correct and the
    /// gain is 0). Euler: the predictive `ẑ(k)`.
    pub fn estimate(&self, y: f64, d: Discretisation) -> [f64; 3] {
        match d {
            Discretisation::Euler => self.z,
            Discretisation::Zoh => {
                let l = self.cache.2;
                let eps = y - self.z[0];
                [
                    self.z[0] + l[0] * eps,
                    self.z[1] + l[1] * eps,
                    self.z[2] + l[2] * eps,
                ]
            }
        }
    }

    /// Advance one step of length `h` with measurement `y` and the control `u` actually applied
    /// over the step.
    pub fn step(&mut self, y: f64, u: f64, p: &EsoParams, d: Discretisation, h: f64) {
        let [z1, z2, z3] = self.z;
        match d {
            Discretisation::Euler => {
                let w = p.omega_o;
                let eps = y - z1;
                self.z = [
                    z1 + h * (z2 + 3.0 * w * eps),
                    z2 + h * (z3 + p.b0 * u + 3.0 * w * w * eps),
                    z3 + h * (w * w * w * eps),
                ];
            }
            Discretisation::Zoh => {
                let l = self.gain(p.omega_o, h);
                let eps = y - z1;
                // Correct with y(k), then predict with the exact ZOH model
                // Φ = [[1, h, h²/2], [0, 1, h], [0, 0, 1]], Γ = b0·[h²/2, h, 0].
                let c = [z1 + l[0] * eps, z2 + l[1] * eps, z3 + l[2] * eps];
                let hh = 0.5 * h * h;
                self.z = [
                    c[0] + h * c[1] + hh * c[2] + p.b0 * hh * u,
                    c[1] + h * c[2] + p.b0 * h * u,
                    c[2],
                ];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Simulate η̈ = b0·u + D(t) exactly enough (sub-stepped) and run the ESO beside it.
    fn run(
        d: Discretisation,
        h: f64,
        dist: impl Fn(f64) -> f64,
        t_end: f64,
    ) -> Vec<(f64, [f64; 3], [f64; 3])> {
        let p = EsoParams {
            omega_o: 25.0,
            b0: 0.5,
        };
        let mut eso = Eso::at(0.0);
        let (mut x, mut v) = (0.0f64, 0.0f64);
        let n = (t_end / h).round() as usize;
        let mut log = Vec::new();
        for k in 0..n {
            let t = k as f64 * h;
            let u = (0.7 * t).sin(); // a known, applied input
            let est = eso.estimate(x, d);
            log.push((t, est, [x, v, dist(t)]));
            eso.step(x, u, &p, d, h);
            let sub = 20;
            let dt = h / sub as f64;
            for j in 0..sub {
                let tj = t + j as f64 * dt;
                let a = p.b0 * u + dist(tj);
                x += v * dt + 0.5 * a * dt * dt;
                v += a * dt;
            }
        }
        log
    }

    #[test]
    fn zoh_gain_places_all_three_poles_at_beta() {
        // Prediction error e(k+1) = Φ(I − L_c·H)·e(k); its characteristic polynomial must be
        // (λ − β)³: trace 3β, sum of principal 2×2 minors 3β², determinant β³.
        let (w, h) = (50.0, 0.01);
        let l = zoh_gain(w, h);
        let b = (-w * h).exp();
        let phi = [[1.0, h, h * h / 2.0], [0.0, 1.0, h], [0.0, 0.0, 1.0]];
        let mut a = [[0.0; 3]; 3];
        for (i, row) in a.iter_mut().enumerate() {
            for (j, aij) in row.iter_mut().enumerate() {
                // (I − L H) has column 0 = e0 − L, other columns = unit vectors.
                let m = |r: usize, c: usize| -> f64 {
                    let id = if r == c { 1.0 } else { 0.0 };
                    if c == 0 {
                        id - l[r]
                    } else {
                        id
                    }
                };
                *aij = (0..3).map(|k| phi[i][k] * m(k, j)).sum();
            }
        }
        let tr = a[0][0] + a[1][1] + a[2][2];
        let m2 = a[0][0] * a[1][1] - a[0][1] * a[1][0] + a[0][0] * a[2][2] - a[0][2] * a[2][0]
            + a[1][1] * a[2][2]
            - a[1][2] * a[2][1];
        let det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
        assert!((tr - 3.0 * b).abs() < 1e-12);
        assert!((m2 - 3.0 * b * b).abs() < 1e-12);
        assert!((det - b * b * b).abs() < 1e-12);
    }

    #[test]
    fn estimates_constant_disturbance_and_velocity() {
        for d in [Discretisation::Zoh, Discretisation::Euler] {
            let log = run(d, 1e-3, |_| 1.5, 3.0);
            // Stated bound: after 1 s (25 observer time constants) |D̂ − D| < 1e-3 and
            // |ẑ2 − η̇| < 1e-3 for ZOH; the predictive Euler estimate lags a sample, so its rate
            // error is about h·|η̈| ≤ 1e-3·2.2: bound 3e-3.
            let v_bound = if d == Discretisation::Zoh { 1e-3 } else { 3e-3 };
            for (t, est, truth) in log.iter().filter(|r| r.0 > 1.0) {
                assert!(
                    (est[2] - truth[2]).abs() < 1e-3,
                    "{d:?} t={t} D err {}",
                    est[2] - truth[2]
                );
                assert!(
                    (est[1] - truth[1]).abs() < v_bound,
                    "{d:?} t={t} v err {}",
                    est[1] - truth[1]
                );
            }
        }
    }

    #[test]
    fn tracks_slowly_varying_disturbance() {
        // D = sin(0.5 t): the steady lag of a triple-pole ESO is ≈ 3·Ḋ/ωo = 3·0.5/25 = 0.06.
        // Stated bound after 2 s: |D̂ − D| < 0.07.
        let log = run(Discretisation::Zoh, 1e-3, |t| (0.5 * t).sin(), 10.0);
        let worst = log
            .iter()
            .filter(|r| r.0 > 2.0)
            .map(|r| (r.1[2] - r.2[2]).abs())
            .fold(0.0, f64::max);
        assert!(worst < 0.07, "worst {worst}");
        assert!(worst > 0.01, "the lag bound is not vacuous: {worst}");
    }

    #[test]
    fn euler_and_zoh_agree_at_small_step() {
        let a = run(Discretisation::Zoh, 1e-4, |t| 1.0 + 0.3 * t, 2.0);
        let b = run(Discretisation::Euler, 1e-4, |t| 1.0 + 0.3 * t, 2.0);
        for (ra, rb) in a.iter().zip(&b).filter(|r| r.0 .0 > 0.5) {
            assert!((ra.1[2] - rb.1[2]).abs() < 5e-3, "{}", ra.1[2] - rb.1[2]);
            assert!((ra.1[1] - rb.1[1]).abs() < 5e-4, "{}", ra.1[1] - rb.1[1]);
        }
    }

    #[test]
    fn euler_rejects_large_steps_zoh_does_not() {
        let p = EsoParams {
            omega_o: 50.0,
            b0: 0.8,
        };
        let e = p.validate_step(Discretisation::Euler, 0.04).unwrap_err();
        assert_eq!(e.rule, Rule::EulerStability);
        assert!(p.validate_step(Discretisation::Euler, 0.039).is_ok());
        assert!(p.validate_step(Discretisation::Zoh, 1.0).is_ok());
    }

    #[test]
    fn zoh_is_stable_at_a_step_where_euler_is_not() {
        let log = run(Discretisation::Zoh, 0.1, |_| 1.0, 20.0);
        let last = log.last().unwrap();
        assert!((last.1[2] - 1.0).abs() < 1e-6);
    }
}
