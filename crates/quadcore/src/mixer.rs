//! The X-configuration mixer, corrected (design §2).
//!
//! Rotors: 1 front-right (+l/√2, −l/√2), 2 rear-right, 3 rear-left, 4 front-left; 1 and 3 spin
//! one way, 2 and 4 the other. With `w_i = ϖ_i²`:
//! `f = C_T·Σw`, `τx = (√2/2)·l·C_T·(−w1 − w2 + w3 + w4)`,
//! `τy = (√2/2)·l·C_T·(−w1 + w2 + w3 − w4)`, `τz = C_M·(w1 − w2 + w3 − w4)`.
//! The paper's τz row `C_M·(w1 + w2 − w3 − w4)` is −(C_M/(√2/2·l·C_T))× its τx row: singular.

use nalgebra::{Matrix4, Vector4};
use serde::{Deserialize, Serialize};

/// Rotor geometry and coefficients.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mixer {
    /// Arm length `l`, m.
    pub l: f64,
    /// Thrust coefficient `C_T`, N·s².
    pub c_t: f64,
    /// Drag-torque coefficient `C_M`, N·m·s².
    pub c_m: f64,
}

impl Default for Mixer {
    /// `l` from the paper; `C_T = 8e-6 N·s²`, `C_M = 5e-7 N·m·s²` (not in the paper): a thrust
    /// to weight of about 2 for 2 kg at 1100 rad/s.
    fn default() -> Self {
        Self {
            l: 0.25,
            c_t: 8e-6,
            c_m: 5e-7,
        }
    }
}

impl Mixer {
    /// `√2/2·l·C_T`.
    #[inline]
    fn arm(&self) -> f64 {
        core::f64::consts::FRAC_1_SQRT_2 * self.l * self.c_t
    }

    /// The matrix `M` with `[f, τx, τy, τz] = M·[ϖ1², ϖ2², ϖ3², ϖ4²]`.
    pub fn matrix(&self) -> Matrix4<f64> {
        let (t, a, c) = (self.c_t, self.arm(), self.c_m);
        Matrix4::new(
            t, t, t, t, //
            -a, -a, a, a, //
            -a, a, a, -a, //
            c, -c, c, -c,
        )
    }

    /// The paper's (singular) matrix, kept for the test that shows it.
    pub fn paper_matrix(&self) -> Matrix4<f64> {
        let (t, a, c) = (self.c_t, self.arm(), self.c_m);
        Matrix4::new(
            t, t, t, t, //
            -a, -a, a, a, //
            -a, a, a, -a, //
            c, c, -c, -c,
        )
    }

    /// Forward map: squared rotor speeds → `[f, τx, τy, τz]`.
    #[inline]
    pub fn forces(&self, w_sq: &Vector4<f64>) -> Vector4<f64> {
        self.matrix() * w_sq
    }

    /// Inverse map `[f, τx, τy, τz]` → squared rotor speeds. The rows of `M` are orthogonal
    /// sign patterns, so `M⁻¹` is their transpose scaled by 1/(4·row scale).
    #[inline]
    pub fn speeds_squared(&self, ft: &Vector4<f64>) -> Vector4<f64> {
        let f = ft[0] / (4.0 * self.c_t);
        let x = ft[1] / (4.0 * self.arm());
        let y = ft[2] / (4.0 * self.arm());
        let z = ft[3] / (4.0 * self.c_m);
        Vector4::new(f - x - y + z, f - x + y - z, f + x + y + z, f + x - y - z)
    }

    /// Rotor speeds for `[f, τx, τy, τz]`, with negative `ϖ²` requests clipped to 0 and speeds
    /// clipped to `omega_max`.
    pub fn speeds(&self, ft: &Vector4<f64>, omega_max: f64) -> [f64; 4] {
        let w = self.speeds_squared(ft);
        let mut out = [0.0; 4];
        for (o, wi) in out.iter_mut().zip(w.iter()) {
            *o = libm::sqrt(wi.max(0.0)).min(omega_max);
        }
        out
    }
}

/// Rotor commands that the rotors can give, and what they then deliver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// Rotor speeds `ϖ1…ϖ4`, rad/s, inside `[ϖmin, ϖmax]`.
    pub omega: [f64; 4],
    /// `[f, τx, τy, τz]` the rotors deliver at `omega` (= the request when it is achievable).
    pub delivered: Vector4<f64>,
}

impl Mixer {
    /// Saturation-aware allocation of `[f, τx, τy, τz]` to rotor speeds in `[omega_min,
    /// omega_max]`, by priority as PX4's multirotor mixer does (roll and pitch first, then the
    /// collective thrust, yaw last). In squared speeds `w = ϖ²`, the request splits into a
    /// roll/pitch part `r_i`, a common thrust part `t` and a yaw part `±z` (the rows of `M⁻¹`):
    /// 1. if the spread `max r − min r` exceeds the range `w_max − w_min`, `r` is scaled down
    ///    (keeping the roll:pitch ratio) and `t` centres it; otherwise `t` is clamped to
    ///    `[w_min − min r, w_max − max r]`, giving up thrust before attitude;
    /// 2. `z` is clamped to the interval that keeps every `t + r_i ± z` inside the range
    ///    (an interval that holds 0), giving up yaw last.
    ///
    /// An achievable request passes through unchanged; the output is always inside the range.
    pub fn allocate(&self, ft: &Vector4<f64>, omega_min: f64, omega_max: f64) -> Allocation {
        let (lo, hi) = (omega_min * omega_min, omega_max * omega_max);
        let t0 = ft[0] / (4.0 * self.c_t);
        let x = ft[1] / (4.0 * self.arm());
        let y = ft[2] / (4.0 * self.arm());
        let z0 = ft[3] / (4.0 * self.c_m);
        // Rows of M⁻¹ (see `speeds_squared`): roll/pitch signs and yaw signs per rotor.
        let mut r = [-x - y, -x + y, x + y, x - y];
        const YAW: [f64; 4] = [1.0, -1.0, 1.0, -1.0];
        let (r_min, r_max) = r
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let t = if r_max - r_min > hi - lo {
            let k = (hi - lo) / (r_max - r_min);
            for v in &mut r {
                *v *= k;
            }
            lo - r_min * k
        } else {
            t0.clamp(lo - r_min, hi - r_max)
        };
        let (mut z_lo, mut z_hi) = (f64::NEG_INFINITY, f64::INFINITY);
        for (ri, s) in r.iter().zip(YAW) {
            let u = t + ri;
            // lo ≤ u + s·z ≤ hi
            let (a, b) = (s * (lo - u), s * (hi - u));
            z_lo = z_lo.max(a.min(b));
            z_hi = z_hi.min(a.max(b));
        }
        let z = z0.clamp(z_lo.min(0.0), z_hi.max(0.0));
        let mut w = Vector4::zeros();
        let mut omega = [0.0; 4];
        for (((wi, oi), ri), s) in w.iter_mut().zip(&mut omega).zip(r).zip(YAW) {
            *wi = (t + ri + s * z).clamp(lo, hi);
            *oi = libm::sqrt(*wi);
        }
        Allocation {
            omega,
            delivered: self.forces(&w),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A 0.68 kg vehicle (the RotorS Hummingbird's rotors): l = 0.17 m, C_T = 8.54858e-6,
    /// C_M = 1.36777e-7, ϖ ∈ [0, 838] rad/s, so f ≤ 4·C_T·838² = 24.01 N.
    fn small() -> Mixer {
        Mixer {
            l: 0.17,
            c_t: 8.54858e-6,
            c_m: 1.36777e-7,
        }
    }

    #[test]
    fn achievable_requests_pass_through_unchanged() {
        let m = small();
        // Hover (6.67 N) with small torques: every w_i is near 1.95e5 rad²/s², far from the
        // limits 0 and 7.02e5.
        let ft = Vector4::new(6.67, 0.05, -0.03, 0.004);
        let a = m.allocate(&ft, 0.0, 838.0);
        assert!((a.delivered - ft).norm() < 1e-12 * ft.norm());
        let plain = m.speeds(&ft, 838.0);
        for (u, v) in a.omega.iter().zip(plain) {
            assert!((u - v).abs() < 1e-9);
        }
    }

    #[test]
    fn roll_and_pitch_come_before_thrust_and_yaw() {
        let m = small();
        // Full thrust (24 N) with a roll torque: the roll torque is kept, thrust gives way.
        // τx = 0.5 N·m needs a spread of 2·0.5/(4·√2/2·0.17·C_T) = 2.43e5 < 7.02e5 rad²/s².
        let a = m.allocate(&Vector4::new(24.0, 0.5, 0.0, 0.0), 0.0, 838.0);
        assert!((a.delivered[1] - 0.5).abs() < 1e-9, "{a:?}");
        assert!(a.delivered[0] < 24.0 - 1.0);
        // Now add a yaw request: it is the one cut (to nothing: two rotors sit at the limit).
        let b = m.allocate(&Vector4::new(24.0, 0.5, 0.0, 0.05), 0.0, 838.0);
        assert!((b.delivered[1] - 0.5).abs() < 1e-9);
        assert!((b.delivered[0] - a.delivered[0]).abs() < 1e-9);
        assert!(b.delivered[3].abs() < 0.05);
        // A roll request beyond what the rotors can give is scaled, keeping roll:pitch.
        let c = m.allocate(&Vector4::new(12.0, 4.0, 2.0, 0.0), 0.0, 838.0);
        assert!((c.delivered[1] / c.delivered[2] - 2.0).abs() < 1e-9);
        assert!(c.delivered[1] < 4.0);
    }

    proptest! {
        #[test]
        fn output_is_always_inside_the_speed_range(
            f in -50.0f64..100.0, tx in -5.0f64..5.0, ty in -5.0f64..5.0, tz in -1.0f64..1.0,
            lo in 0.0f64..300.0,
        ) {
            let a = small().allocate(&Vector4::new(f, tx, ty, tz), lo, 838.0);
            for w in a.omega {
                prop_assert!(w >= lo * (1.0 - 1e-12) && w <= 838.0 * (1.0 + 1e-12), "{a:?}");
            }
        }
    }

    #[test]
    fn round_trip() {
        let m = Mixer::default();
        let w = Vector4::new(1.0e6, 1.1e6, 0.9e6, 1.05e6);
        let back = m.speeds_squared(&m.forces(&w));
        assert!((back - w).norm() < 1e-6 * w.norm());
        // and the closed-form inverse is the matrix inverse
        let inv = m.matrix().try_inverse().unwrap();
        let ft = Vector4::new(20.0, 0.3, -0.2, 0.05);
        assert!((inv * ft - m.speeds_squared(&ft)).norm() < 1e-9 * (inv * ft).norm());
    }

    #[test]
    fn paper_mixer_is_singular_ours_is_not() {
        let m = Mixer::default();
        let scale = m.c_t * m.arm() * m.arm() * m.c_m; // product of the row scales
        assert!((m.paper_matrix().determinant() / scale).abs() < 1e-9);
        assert_eq!(m.paper_matrix().rank(1e-12), 3);
        // ours: det = 16·(row scales), the rows being orthogonal ±1 patterns of norm 2
        assert!((m.matrix().determinant() / scale).abs() > 15.9);
        assert_eq!(m.matrix().rank(1e-12), 4);
    }

    #[test]
    fn clipping() {
        let m = Mixer::default();
        // pure large roll torque request: two rotors would need negative ϖ²
        let s = m.speeds(&Vector4::new(1.0, 5.0, 0.0, 0.0), 1500.0);
        assert_eq!(s[0], 0.0);
        assert_eq!(s[1], 0.0);
        assert!(s[2] > 0.0 && s[3] > 0.0);
        let s = m.speeds(&Vector4::new(1e9, 0.0, 0.0, 0.0), 1500.0);
        assert_eq!(s, [1500.0; 4]);
    }
}
