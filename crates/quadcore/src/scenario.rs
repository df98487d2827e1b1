//! The paper's benchmark scenario (design §4): helix reference, disturbance profiles, start at rest
//! at the origin, horizon 0–40 s; the other named scenarios of the Python package ([`Scenario`]:
//! hover, step, figure-eight, gusts) and the online metrics a scenario FMU accumulates
//! ([`OnlineMetrics`], design §8–§9).
//!
//! These profiles are the only implementation: the scenario FMU (`QuadrotorScenario`) serves
//! them to any FMI master (the Python package's loop included) and `quadsim` calls them
//! directly, both at `t_k = k·h` with the `libm` crate's `sin`/`cos`.

use serde::{Deserialize, Serialize};

use crate::controller::Reference;

/// Horizon of the paper's simulation, s.
pub const HORIZON: f64 = 40.0;

/// The communication points `t_k = k·h` of a run to `stop`: every step `[t_k, t_k + h)` ends
/// at or before `stop`, so `floor(stop/h)` (robust to rounding: 0.3/0.1 gives 3), at least 1.
/// The Python package (`quadfmu.simulation.number_of_steps`) uses the same rule.
pub fn number_of_steps(stop: f64, h: f64) -> usize {
    libm::floor(stop / h + 1e-9).max(1.0) as usize
}

/// The helix `x = cos(0.5t)`, `y = sin(0.5t)`, `z = 0.2t + 2`, `ψ = π/3`.
pub fn paper_reference(t: f64) -> Reference {
    let (s, c) = libm::sincos(0.5 * t);
    Reference {
        pos: [c, s, 0.2 * t + 2.0],
        psi: core::f64::consts::FRAC_PI_3,
    }
}

/// The paper's disturbance accelerations `[d1..d6]` (m/s², rad/s²) at `t`:
/// X, Y: 0.5 on [10, 20), 0.5·sin(0.5t) + 0.5 on [20, 30), −0.5 on [30, 40);
/// Z: −2 + 0.02t on [0, 40]; φ, θ, ψ: 0.2 on [0, 20), 0.2·sin(0.5t) + 0.2 on [20, 30),
/// −0.2 on [30, 40). Zero elsewhere.
pub fn paper_disturbance(t: f64) -> [f64; 6] {
    let sin = libm::sin(0.5 * t);
    let xy = if (10.0..20.0).contains(&t) {
        0.5
    } else if (20.0..30.0).contains(&t) {
        0.5 * sin + 0.5
    } else if (30.0..40.0).contains(&t) {
        -0.5
    } else {
        0.0
    };
    let z = if (0.0..=40.0).contains(&t) {
        -2.0 + 0.02 * t
    } else {
        0.0
    };
    let att = if (0.0..20.0).contains(&t) {
        0.2
    } else if (20.0..30.0).contains(&t) {
        0.2 * sin + 0.2
    } else if (30.0..40.0).contains(&t) {
        -0.2
    } else {
        0.0
    };
    [xy, xy, z, att, att, att]
}

/// Hover point of the `hover` and `gusts` scenarios: `(0, 0, 1)`, `ψ = 0`.
pub fn hover_reference(_t: f64) -> Reference {
    Reference {
        pos: [0.0, 0.0, 1.0],
        psi: 0.0,
    }
}

/// Time of the `step` scenario's step, s.
pub const STEP_TIME: f64 = 1.0;

/// The `step` scenario: `(0, 0, 0)` before [`STEP_TIME`], `(1, 1, 1)` from it on (`t ≥ 1 s`),
/// `ψ = 0`.
pub fn step_reference(t: f64) -> Reference {
    let v = if t >= STEP_TIME { 1.0 } else { 0.0 };
    Reference {
        pos: [v, v, v],
        psi: 0.0,
    }
}

/// Amplitude `a` (m) and angular rate `ω` (rad/s) of the figure-eight.
pub const FIGURE8_A: f64 = 1.0;
pub const FIGURE8_OMEGA: f64 = 0.5;

/// The lemniscate of Gerono `x = a·sin(ωt)`, `y = (a/2)·sin(2ωt)`, `z = 1`, `ψ = 0`
/// (`a = 1`, `ω = 0.5`).
pub fn figure8_reference(t: f64) -> Reference {
    let wt = FIGURE8_OMEGA * t;
    Reference {
        pos: [
            FIGURE8_A * libm::sin(wt),
            0.5 * FIGURE8_A * libm::sin(2.0 * wt),
            1.0,
        ],
        psi: 0.0,
    }
}

/// One "1 − cosine" gust on one channel: `amp/2·(1 − cos(2π(t − t0)/T))` on `[t0, t0 + T)`,
/// zero elsewhere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gust {
    /// Disturbance channel 0..6 (`d_x … d_psi`).
    pub channel: usize,
    /// Start, s.
    pub t0: f64,
    /// Duration `T`, s.
    pub duration: f64,
    /// Peak value (m/s² or rad/s²), reached at `t0 + T/2`.
    pub amplitude: f64,
}

impl Gust {
    /// The gust's value at `t`.
    pub fn value(&self, t: f64) -> f64 {
        if t >= self.t0 && t < self.t0 + self.duration {
            let phase = 2.0 * core::f64::consts::PI * (t - self.t0) / self.duration;
            0.5 * self.amplitude * (1.0 - libm::cos(phase))
        } else {
            0.0
        }
    }
}

/// The `gusts` scenario's eight deterministic gusts.
pub const GUSTS: [Gust; 8] = [
    Gust {
        channel: 0,
        t0: 3.0,
        duration: 2.0,
        amplitude: 1.0,
    },
    Gust {
        channel: 1,
        t0: 6.0,
        duration: 3.0,
        amplitude: -0.8,
    },
    Gust {
        channel: 2,
        t0: 9.0,
        duration: 2.0,
        amplitude: -1.5,
    },
    Gust {
        channel: 0,
        t0: 14.0,
        duration: 1.0,
        amplitude: -1.2,
    },
    Gust {
        channel: 1,
        t0: 14.5,
        duration: 1.5,
        amplitude: 1.2,
    },
    Gust {
        channel: 3,
        t0: 4.0,
        duration: 1.0,
        amplitude: 0.3,
    },
    Gust {
        channel: 4,
        t0: 11.0,
        duration: 1.5,
        amplitude: -0.3,
    },
    Gust {
        channel: 5,
        t0: 17.0,
        duration: 2.0,
        amplitude: 0.2,
    },
];

/// The sum of [`GUSTS`] at `t`, accumulated per channel in list order.
pub fn gusts_disturbance(t: f64) -> [f64; 6] {
    let mut d = [0.0; 6];
    for g in &GUSTS {
        d[g.channel] += g.value(t);
    }
    d
}

/// A named scenario: reference, disturbance profile and default stop time. [`Scenario::code`]
/// is the scenario FMU's `scenario` parameter, [`Scenario::name`] the Python package's name.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Scenario {
    /// 1 — design §4: the helix with the paper's disturbances, 40 s.
    #[default]
    Paper,
    /// 2 — hover at `(0, 0, 1)`, `ψ = 0`, no disturbance, 10 s.
    Hover,
    /// 3 — 1 m step in x, y, z at `t = 1 s` from the origin, no disturbance, 10 s.
    Step,
    /// 4 — the figure-eight at `z = 1`, no disturbance, 40 s.
    Figure8,
    /// 5 — hover under [`GUSTS`], 20 s.
    Gusts,
}

impl Scenario {
    /// Every scenario, in code order.
    pub const ALL: [Scenario; 5] = [
        Scenario::Paper,
        Scenario::Hover,
        Scenario::Step,
        Scenario::Figure8,
        Scenario::Gusts,
    ];

    pub fn code(self) -> i32 {
        match self {
            Scenario::Paper => 1,
            Scenario::Hover => 2,
            Scenario::Step => 3,
            Scenario::Figure8 => 4,
            Scenario::Gusts => 5,
        }
    }

    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            1 => Some(Scenario::Paper),
            2 => Some(Scenario::Hover),
            3 => Some(Scenario::Step),
            4 => Some(Scenario::Figure8),
            5 => Some(Scenario::Gusts),
            _ => None,
        }
    }

    /// The Python package's name of the scenario.
    pub fn name(self) -> &'static str {
        match self {
            Scenario::Paper => "paper",
            Scenario::Hover => "hover",
            Scenario::Step => "step",
            Scenario::Figure8 => "figure8",
            Scenario::Gusts => "gusts",
        }
    }

    /// The raw reference at `t`.
    pub fn reference(self, t: f64) -> Reference {
        match self {
            Scenario::Paper => paper_reference(t),
            Scenario::Hover | Scenario::Gusts => hover_reference(t),
            Scenario::Step => step_reference(t),
            Scenario::Figure8 => figure8_reference(t),
        }
    }

    /// The disturbance accelerations `[d1..d6]` at `t`.
    pub fn disturbance(self, t: f64) -> [f64; 6] {
        match self {
            Scenario::Paper => paper_disturbance(t),
            Scenario::Hover | Scenario::Step | Scenario::Figure8 => [0.0; 6],
            Scenario::Gusts => gusts_disturbance(t),
        }
    }

    /// Default stop time, s.
    pub fn stop(self) -> f64 {
        match self {
            Scenario::Paper | Scenario::Figure8 => HORIZON,
            Scenario::Hover | Scenario::Step => 10.0,
            Scenario::Gusts => 20.0,
        }
    }
}

/// Tilt of the body z axis from the vertical, `acos(clamp(cos φ·cos θ, −1, 1))` (rad).
pub fn tilt(phi: f64, theta: f64) -> f64 {
    libm::acos((libm::cos(phi) * libm::cos(theta)).clamp(-1.0, 1.0))
}

/// Start of the chatter window of design §9, s.
pub const CHATTER_START: f64 = 3.0;
/// Start of the RMS window (the transient excluded), s.
pub const RMS_START: f64 = 10.0;

/// The windows of the windowed metrics.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MetricWindows {
    /// Chatter counts the samples with `t_k ≥ chatter_start`.
    pub chatter_start: f64,
    /// RMS counts the samples with `t_k ≥ rms_start`.
    pub rms_start: f64,
}

impl Default for MetricWindows {
    fn default() -> Self {
        Self {
            chatter_start: CHATTER_START,
            rms_start: RMS_START,
        }
    }
}

/// Tracking and control metrics accumulated one sample at a time (no allocation), from the
/// values held over each step `[t_k, t_k + h)`; e = reference − pose (design §1).
///
/// * `ise[i] = Σ_k e_{k,i}²·h_k` (rectangle rule, design §4);
/// * chatter = mean over the samples `k ≥ 1` with `t_k ≥ chatter_start` of
///   `|τx_k − τx_{k−1}| + |τy_k − τy_{k−1}| + |τz_k − τz_{k−1}|` (design §9), 0 without any;
/// * `peak_tilt = max_k acos(clamp(cos φ_k·cos θ_k, −1, 1))` (rad);
/// * `max_error = max_k max_i |e_{k,i}|`;
/// * `rms[i] = sqrt(mean e_{k,i}²)` over the samples with `t_k ≥ rms_start`, 0 without any;
/// * `rms_norm = sqrt(mean |e_k|²)`, the RMS of the position error norm over the same samples
///   (tuning protocol 2's f1 term, design §9), 0 without any;
/// * rotor jitter = mean over the chatter window's samples of `Σ_i |ϖ_{k,i} − ϖ_{k−1,i}|`, the
///   commanded rotor speeds (design §9, rad/s per step), 0 without any;
/// * `peak_thrust = max_k f_k` (0 before the first sample).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OnlineMetrics {
    /// Samples taken.
    pub samples: u64,
    pub ise: [f64; 3],
    pub peak_tilt: f64,
    pub max_error: f64,
    pub peak_thrust: f64,
    chatter_sum: f64,
    chatter_samples: u64,
    /// Torques of the previous sample (valid when `samples > 0`).
    prev_tau: [f64; 3],
    jitter_sum: f64,
    /// Rotor speeds of the previous sample (valid when `samples > 0`).
    prev_omega: [f64; 4],
    rms_sum: [f64; 3],
    rms_samples: u64,
}

impl OnlineMetrics {
    /// Take the sample at `t` held for the step `h`: reference `r`, pose
    /// `[x, y, z, φ, θ, ψ]`, command `[f, τx, τy, τz]`, commanded rotor speeds `omega`.
    #[allow(clippy::too_many_arguments)]
    pub fn sample(
        &mut self,
        w: &MetricWindows,
        t: f64,
        h: f64,
        r: &Reference,
        pose: &[f64; 6],
        command: &[f64; 4],
        omega: &[f64; 4],
    ) {
        let in_rms = t >= w.rms_start;
        for (i, (&reference, &position)) in r.pos.iter().zip(pose).enumerate() {
            let e = reference - position;
            let e2 = e * e;
            self.ise[i] += e2 * h;
            self.max_error = self.max_error.max(libm::fabs(e));
            if in_rms {
                self.rms_sum[i] += e2;
            }
        }
        if in_rms {
            self.rms_samples += 1;
        }
        self.peak_tilt = self.peak_tilt.max(tilt(pose[3], pose[4]));
        let tau = [command[1], command[2], command[3]];
        if self.samples > 0 && t >= w.chatter_start {
            self.chatter_sum += libm::fabs(tau[0] - self.prev_tau[0])
                + libm::fabs(tau[1] - self.prev_tau[1])
                + libm::fabs(tau[2] - self.prev_tau[2]);
            self.jitter_sum += libm::fabs(omega[0] - self.prev_omega[0])
                + libm::fabs(omega[1] - self.prev_omega[1])
                + libm::fabs(omega[2] - self.prev_omega[2])
                + libm::fabs(omega[3] - self.prev_omega[3]);
            self.chatter_samples += 1;
        }
        self.peak_thrust = if self.samples == 0 {
            command[0]
        } else {
            self.peak_thrust.max(command[0])
        };
        self.prev_tau = tau;
        self.prev_omega = *omega;
        self.samples += 1;
    }

    /// Mean torque change per sample in the chatter window (0 without any sample in it).
    pub fn chatter(&self) -> f64 {
        if self.chatter_samples == 0 {
            0.0
        } else {
            self.chatter_sum / self.chatter_samples as f64
        }
    }

    /// Mean rotor-speed change per sample in the chatter window, rad/s (0 without any sample
    /// in it).
    pub fn rotor_jitter(&self) -> f64 {
        if self.chatter_samples == 0 {
            0.0
        } else {
            self.jitter_sum / self.chatter_samples as f64
        }
    }

    /// RMS of the error norm `|e|` over the RMS window (0 without any sample in it):
    /// `sqrt(Σ_k |e_k|² / n)`, i.e. `sqrt(rms_x² + rms_y² + rms_z²)`.
    pub fn rms_norm(&self) -> f64 {
        if self.rms_samples == 0 {
            0.0
        } else {
            let s = self.rms_sum[0] + self.rms_sum[1] + self.rms_sum[2];
            libm::sqrt(s / self.rms_samples as f64)
        }
    }

    /// RMS error per axis over the RMS window (0 without any sample in it).
    pub fn rms(&self) -> [f64; 3] {
        if self.rms_samples == 0 {
            [0.0; 3]
        } else {
            let n = self.rms_samples as f64;
            self.rms_sum.map(|s| libm::sqrt(s / n))
        }
    }

    /// Every accumulated value is finite.
    pub fn is_finite(&self) -> bool {
        self.ise.iter().chain(&self.rms_sum).all(|v| v.is_finite())
            && self.chatter_sum.is_finite()
            && self.jitter_sum.is_finite()
            && self.peak_thrust.is_finite()
            && self.max_error.is_finite()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_end_by_the_stop_time() {
        assert_eq!(number_of_steps(40.0, 1e-3), 40_000);
        assert_eq!(number_of_steps(0.3, 0.1), 3); // 0.3/0.1 = 2.9999999999999996
        assert_eq!(number_of_steps(0.0155, 1e-3), 15); // round() would give 16
        assert_eq!(number_of_steps(1e-4, 1e-3), 1);
    }

    #[test]
    fn scenario_codes_round_trip() {
        for (i, s) in Scenario::ALL.iter().enumerate() {
            assert_eq!(s.code(), i as i32 + 1);
            assert_eq!(Scenario::from_code(s.code()), Some(*s));
        }
        assert_eq!(Scenario::from_code(0), None);
        assert_eq!(Scenario::from_code(6), None);
        assert_eq!(Scenario::default(), Scenario::Paper);
        let stops = Scenario::ALL.map(Scenario::stop);
        assert_eq!(stops, [40.0, 10.0, 10.0, 40.0, 20.0]);
    }

    #[test]
    fn paper_scenario_is_the_paper_profiles() {
        for k in 0..4100 {
            let t = k as f64 * 0.01;
            assert_eq!(Scenario::Paper.reference(t), paper_reference(t));
            assert_eq!(Scenario::Paper.disturbance(t), paper_disturbance(t));
            // sincos gives the bits of sin and cos taken separately.
            let r = paper_reference(t);
            assert_eq!(r.pos[0].to_bits(), libm::cos(0.5 * t).to_bits());
            assert_eq!(r.pos[1].to_bits(), libm::sin(0.5 * t).to_bits());
        }
    }

    #[test]
    fn hover_and_step() {
        let hover = Reference {
            pos: [0.0, 0.0, 1.0],
            psi: 0.0,
        };
        assert_eq!(Scenario::Hover.reference(7.0), hover);
        assert_eq!(Scenario::Gusts.reference(7.0), hover);
        assert_eq!(Scenario::Hover.disturbance(7.0), [0.0; 6]);
        assert_eq!(Scenario::Step.reference(0.999).pos, [0.0; 3]);
        assert_eq!(Scenario::Step.reference(1.0).pos, [1.0; 3]);
        assert_eq!(Scenario::Step.reference(5.0).psi, 0.0);
        assert_eq!(Scenario::Step.disturbance(5.0), [0.0; 6]);
    }

    #[test]
    fn figure8_values() {
        let r = Scenario::Figure8.reference(0.0);
        assert_eq!(r.pos, [0.0, 0.0, 1.0]);
        // t = π: x = sin(π/2) = 1, y = 0.5·sin(π) ≈ 0.
        let r = Scenario::Figure8.reference(core::f64::consts::PI);
        assert!((r.pos[0] - 1.0).abs() < 1e-15 && r.pos[1].abs() < 1e-15);
        // t = π/2: x = sin(π/4) = √2/2, y = 0.5·sin(π/2) = 0.5.
        let r = Scenario::Figure8.reference(core::f64::consts::FRAC_PI_2);
        assert!((r.pos[0] - core::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
        assert!((r.pos[1] - 0.5).abs() < 1e-15);
        assert_eq!(Scenario::Figure8.disturbance(3.0), [0.0; 6]);
    }

    #[test]
    fn gusts_by_hand() {
        let d = |t| Scenario::Gusts.disturbance(t);
        // Before every gust and at a gust's (open) end: zero.
        assert_eq!(d(2.999), [0.0; 6]);
        assert_eq!(d(5.0)[0], 0.0);
        // Gust 1 (x, t0 3, T 2, amp 1) at its start: 0.5·(1 − cos 0) = 0.
        assert_eq!(d(3.0)[0], 0.0);
        // Its middle t = 4: 0.5·(1 − cos π) = 1; gust 6 (φ, t0 4, T 1, 0.3) starts: 0.
        assert!((d(4.0)[0] - 1.0).abs() < 1e-15);
        assert_eq!(d(4.0)[3], 0.0);
        // t = 4.5: x 0.5·(1 − cos(2π·1.5/2)) = 0.5·(1 − 0) = 0.5; φ 0.15·(1 − cos π) = 0.3.
        assert!((d(4.5)[0] - 0.5).abs() < 1e-15);
        assert!((d(4.5)[3] - 0.3).abs() < 1e-15);
        // y at t = 7.5 (t0 6, T 3, −0.8): −0.4·(1 − cos π) = −0.8.
        assert!((d(7.5)[1] + 0.8).abs() < 1e-15);
        // z at t = 10 (t0 9, T 2, −1.5): −1.5; θ at 11.75 (t0 11, T 1.5, −0.3): −0.3.
        assert!((d(10.0)[2] + 1.5).abs() < 1e-15);
        assert!((d(11.75)[4] + 0.3).abs() < 1e-15);
        // x at 14.5 (t0 14, T 1, −1.2): −1.2; y at 14.5 starts: 0; y at 15.25: 1.2.
        assert!((d(14.5)[0] + 1.2).abs() < 1e-15);
        assert_eq!(d(14.5)[1], 0.0);
        assert!((d(15.25)[1] - 1.2).abs() < 1e-15);
        // ψ at 18 (t0 17, T 2, 0.2): 0.2; after the last gust: zero.
        assert!((d(18.0)[5] - 0.2).abs() < 1e-15);
        assert_eq!(d(19.0), [0.0; 6]);
        assert_eq!(d(30.0), [0.0; 6]);
    }

    fn pose(x: f64, y: f64, z: f64, phi: f64, theta: f64) -> [f64; 6] {
        [x, y, z, phi, theta, 0.0]
    }

    #[test]
    fn metrics_by_hand() {
        let w = MetricWindows {
            chatter_start: 0.5,
            rms_start: 1.0,
        };
        let r = Reference {
            pos: [1.0, 0.0, 2.0],
            psi: 0.0,
        };
        let mut m = OnlineMetrics::default();
        assert_eq!((m.chatter(), m.rms()), (0.0, [0.0; 3]));
        assert_eq!((m.rotor_jitter(), m.rms_norm()), (0.0, 0.0));
        // t = 0, h = 0.5: e = (1, 0, 2) − (0, 0, 1) = (1, 0, 1); τ = (1, 0, 0), f = 20;
        // ϖ = (100, 100, 100, 100).
        m.sample(
            &w,
            0.0,
            0.5,
            &r,
            &pose(0.0, 0.0, 1.0, 0.0, 0.0),
            &[20.0, 1.0, 0.0, 0.0],
            &[100.0; 4],
        );
        // t = 0.5: e = (1, 1, 0) with pose (0, −1, 2); τ = (−1, 2, 0.5), f = 25; tilt φ = 0.3;
        // ϖ = (110, 90, 100, 100).
        m.sample(
            &w,
            0.5,
            0.5,
            &r,
            &pose(0.0, -1.0, 2.0, 0.3, 0.0),
            &[25.0, -1.0, 2.0, 0.5],
            &[110.0, 90.0, 100.0, 100.0],
        );
        // t = 1.0: e = (−2, 0, 0.5) with pose (3, 0, 1.5); τ = (−1, 2, 0.5), f = 22; ϖ held.
        m.sample(
            &w,
            1.0,
            0.5,
            &r,
            &pose(3.0, 0.0, 1.5, 0.0, -0.1),
            &[22.0, -1.0, 2.0, 0.5],
            &[110.0, 90.0, 100.0, 100.0],
        );
        // t = 1.5: e = (0, 0.5, 0); τ = (0, 0, 0); ϖ = (100, 100, 103, 97).
        m.sample(
            &w,
            1.5,
            0.5,
            &r,
            &pose(1.0, -0.5, 2.0, 0.0, 0.0),
            &[22.0, 0.0, 0.0, 0.0],
            &[100.0, 100.0, 103.0, 97.0],
        );
        assert_eq!(m.samples, 4);
        // ISE x = (1 + 1 + 4 + 0)·0.5 = 3; y = (0 + 1 + 0 + 0.25)·0.5 = 0.625;
        // z = (1 + 0 + 0.25 + 0)·0.5 = 0.625.
        assert_eq!(m.ise, [3.0, 0.625, 0.625]);
        // Chatter over k = 1, 2, 3 (t ≥ 0.5): |−2| + 2 + 0.5 = 4.5, 0, 1 + 2 + 0.5 = 3.5;
        // mean 8/3.
        assert!((m.chatter() - 8.0 / 3.0).abs() < 1e-15);
        // RMS over t ≥ 1 (two samples): x sqrt((4 + 0)/2) = √2, y sqrt(0.25/2), z sqrt(0.25/2).
        let rms = m.rms();
        assert!((rms[0] - 2f64.sqrt()).abs() < 1e-15);
        assert!((rms[1] - 0.125f64.sqrt()).abs() < 1e-15);
        assert!((rms[2] - 0.125f64.sqrt()).abs() < 1e-15);
        // RMS of |e| over the same two samples: |e|² = 4 + 0.25 and 0.25, mean 2.25, root 1.5
        // (= sqrt(rms_x² + rms_y² + rms_z²) = sqrt(2 + 0.125 + 0.125)).
        assert_eq!(m.rms_norm(), 1.5);
        // Rotor jitter over k = 1, 2, 3: 10 + 10 + 0 + 0 = 20, 0, 10 + 10 + 3 + 3 = 26;
        // mean 46/3.
        assert!((m.rotor_jitter() - 46.0 / 3.0).abs() < 1e-14);
        // Peak tilt: acos(cos 0.3) = 0.3; max |e| = 2; peak thrust 25.
        assert!((m.peak_tilt - 0.3).abs() < 1e-15);
        assert_eq!(m.max_error, 2.0);
        assert_eq!(m.peak_thrust, 25.0);
        assert!(m.is_finite());
    }

    #[test]
    fn chatter_needs_a_previous_sample_and_the_window() {
        let w = MetricWindows {
            chatter_start: 0.0,
            rms_start: 100.0,
        };
        let r = Reference::default();
        let mut m = OnlineMetrics::default();
        // The first sample has no predecessor: no chatter even inside the window.
        m.sample(
            &w,
            0.0,
            1e-3,
            &r,
            &[0.0; 6],
            &[-3.0, 5.0, 0.0, 0.0],
            &[7.0; 4],
        );
        assert_eq!((m.chatter(), m.rotor_jitter()), (0.0, 0.0));
        // Negative thrusts: the peak is the largest of them, not 0.
        assert_eq!(m.peak_thrust, -3.0);
        m.sample(
            &w,
            1e-3,
            1e-3,
            &r,
            &[0.0; 6],
            &[-4.0, 4.0, 1.0, -1.0],
            &[8.0, 7.0, 5.0, 7.0],
        );
        // |4 − 5| + |1 − 0| + |−1 − 0| = 3 over one sample.
        assert_eq!(m.chatter(), 3.0);
        // |8 − 7| + 0 + |5 − 7| + 0 = 3 over the same sample.
        assert_eq!(m.rotor_jitter(), 3.0);
        assert_eq!(m.peak_thrust, -3.0);
        // Nothing in the RMS window yet.
        assert_eq!((m.rms(), m.rms_norm()), ([0.0; 3], 0.0));
        // A window that starts later ignores the earlier changes but uses the sample before it.
        let late = MetricWindows {
            chatter_start: 1e-3,
            rms_start: 0.0,
        };
        let mut m = OnlineMetrics::default();
        m.sample(
            &late,
            0.0,
            1e-3,
            &r,
            &[0.0; 6],
            &[0.0, 5.0, 0.0, 0.0],
            &[9.0; 4],
        );
        m.sample(
            &late,
            1e-3,
            1e-3,
            &r,
            &[0.0; 6],
            &[0.0, 4.0, 0.0, 0.0],
            &[9.0, 9.5, 9.0, 9.0],
        );
        assert_eq!((m.chatter(), m.rotor_jitter()), (1.0, 0.5));
        // Tilt of a level vehicle is 0; cos·cos = cos²(π) = 1 too (clamped acos).
        m.sample(
            &late,
            2e-3,
            1e-3,
            &r,
            &[
                0.0,
                0.0,
                0.0,
                core::f64::consts::PI,
                core::f64::consts::PI,
                0.0,
            ],
            &[0.0; 4],
            &[9.0; 4],
        );
        assert!(m.peak_tilt.abs() < 1e-7);
    }

    #[test]
    fn reference_values() {
        let r = paper_reference(0.0);
        assert_eq!(r.pos, [1.0, 0.0, 2.0]);
        let r = paper_reference(10.0);
        assert!((r.pos[0] - 5f64.cos()).abs() < 1e-15 && (r.pos[2] - 4.0).abs() < 1e-15);
    }

    #[test]
    fn disturbance_boundaries() {
        assert_eq!(paper_disturbance(9.999)[0], 0.0);
        assert_eq!(paper_disturbance(10.0)[0], 0.5);
        // at t = 20: sin(10)·0.5 + 0.5
        assert!((paper_disturbance(20.0)[1] - (0.5 * 10f64.sin() + 0.5)).abs() < 1e-15);
        assert_eq!(paper_disturbance(30.0)[0], -0.5);
        assert_eq!(paper_disturbance(40.0)[0], 0.0);
        assert!((paper_disturbance(40.0)[2] + 1.2).abs() < 1e-15);
        assert_eq!(paper_disturbance(0.0)[3], 0.2);
        assert_eq!(paper_disturbance(35.0)[5], -0.2);
    }
}
