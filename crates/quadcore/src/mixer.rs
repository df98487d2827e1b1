//! The X-configuration mixer, corrected (SPEC §2).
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

#[cfg(test)]
mod tests {
    use super::*;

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
