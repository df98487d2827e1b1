//! The paper's benchmark scenario (SPEC §4): helix reference, disturbance profiles, start at rest
//! at the origin, horizon 0–40 s.

use crate::controller::Reference;

/// Horizon of the paper's simulation, s.
pub const HORIZON: f64 = 40.0;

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

#[cfg(test)]
mod tests {
    use super::*;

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
