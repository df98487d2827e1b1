//! Han's tracking differentiator (TD) with the canonical discrete `fhan` (design §3).

use crate::error::{positive, ParamError};
use crate::math::sign;
use serde::{Deserialize, Serialize};

/// `fsg(x, d) = (sign(x + d) − sign(x − d))/2`: 1 inside `|x| < d`, 0 outside.
#[inline]
fn fsg(x: f64, d: f64) -> f64 {
    (sign(x + d) - sign(x - d)) * 0.5
}

/// Han's time-optimal synthesis function `fhan(x1, x2, r, h0)` for the double integrator.
///
/// `x1` is the position error (state − target), `x2` the velocity, `r` the speed factor (the
/// acceleration bound), `h0` the filter factor. With `d = r·h0²`, `a0 = h0·x2`, `y = x1 + a0`,
/// `a1 = √(d(d + 8|y|))`, `a2 = a0 + sign(y)(a1 − d)/2`:
/// `a = (a0 + y)·fsg(y, d) + a2·(1 − fsg(y, d))` and
/// `fhan = −r·(a/d)·fsg(a, d) − r·sign(a)·(1 − fsg(a, d))`. Note the last line uses `fsg(a, d)`,
/// not `fsg(y, d)` as some public code has it.
pub fn fhan(x1: f64, x2: f64, r: f64, h0: f64) -> f64 {
    let d = r * h0 * h0;
    let a0 = h0 * x2;
    let y = x1 + a0;
    let fy = fsg(y, d);
    // `a = (a0 + y)·fy + a2·(1 − fy)`, `a2` (and its square root) only where it counts: inside
    // the linear zone (`fy = 1`, where a tracking TD spends most samples) the sum is `a0 + y`
    // exactly, outside (`fy = 0`) it is `a2`; on its edge (`fy = 1/2`) both.
    let a = if fy == 1.0 {
        a0 + y
    } else {
        let a1 = libm::sqrt(d * (d + 8.0 * libm::fabs(y)));
        let a2 = a0 + sign(y) * (a1 - d) * 0.5;
        if fy == 0.0 {
            a2
        } else {
            (a0 + y) * fy + a2 * (1.0 - fy)
        }
    };
    // `−r·(a/d)·fa − r·sign(a)·(1 − fa)`, likewise by zone.
    let fa = fsg(a, d);
    if fa == 1.0 {
        -r * (a / d)
    } else if fa == 0.0 {
        -r * sign(a)
    } else {
        -r * (a / d) * fa - r * sign(a) * (1.0 - fa)
    }
}

/// Parameters of the cascaded TD of one channel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TdParams {
    /// `r1`: speed factor of the first TD (tracks the reference), in units/s².
    pub r1: f64,
    /// `r2`: speed factor of the second TD (tracks `v2`), in units/s³.
    pub r2: f64,
    /// `h0`: filter factor, s. The TD uses `max(h0, h)` so that a step `h` larger than `h0`
    /// never makes it chatter.
    pub h0: f64,
}

impl TdParams {
    pub fn validate(&self) -> Result<(), ParamError> {
        positive("td.r1", self.r1)?;
        positive("td.r2", self.r2)?;
        positive("td.h0", self.h0)
    }
}

/// The paper's cascade of two second-order TDs:
/// `v̇1 = v2, v̇2 = fhan(v1 − v, v2, r1, h0)`; `v̇3 = v4, v̇4 = fhan(v3 − v2, v4, r2, h0)`.
/// `v1 ≈ v`, `v2 ≈ v̇`, `v4 ≈ v̈`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrackingDifferentiator {
    /// `[v1, v2, v3, v4]`.
    pub v: [f64; 4],
}

impl TrackingDifferentiator {
    /// Start at rest at `v0` (`v1 = v0`, all derivatives 0).
    pub fn at(v0: f64) -> Self {
        Self {
            v: [v0, 0.0, 0.0, 0.0],
        }
    }

    /// Smoothed reference `v1`.
    #[inline]
    pub fn value(&self) -> f64 {
        self.v[0]
    }
    /// First derivative `v2`.
    #[inline]
    pub fn rate(&self) -> f64 {
        self.v[1]
    }
    /// Second derivative `v4`.
    #[inline]
    pub fn accel(&self) -> f64 {
        self.v[3]
    }

    /// One forward-Euler step of length `h` towards target `target` (old states on the right).
    pub fn step(&mut self, target: f64, p: &TdParams, h: f64) {
        let h0 = p.h0.max(h);
        let [v1, v2, v3, v4] = self.v;
        self.v = [
            v1 + h * v2,
            v2 + h * fhan(v1 - target, v2, p.r1, h0),
            v3 + h * v4,
            v4 + h * fhan(v3 - v2, v4, p.r2, h0),
        ];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fhan_linear_zone_by_hand() {
        // r = 1, h0 = 1 → d = 1. x1 = 0.2, x2 = 0.1: a0 = 0.1, y = 0.3, |y| < d → fsg(y) = 1,
        // a = a0 + y = 0.4, |a| < d → fsg(a) = 1, fhan = −r·a/d = −0.4.
        assert!((fhan(0.2, 0.1, 1.0, 1.0) + 0.4).abs() < 1e-15);
        // r = 4, h0 = 0.5 → d = 1. x1 = −0.3, x2 = 0.2: a0 = 0.1, y = −0.2, a = −0.1,
        // fhan = −4·(−0.1)/1 = 0.4.
        assert!((fhan(-0.3, 0.2, 4.0, 0.5) - 0.4).abs() < 1e-15);
    }

    #[test]
    fn fhan_saturated_zone_by_hand() {
        // r = 1, h0 = 1, d = 1; x1 = 5, x2 = 0: a0 = 0, y = 5, a1 = √(1·(1 + 40)) = √41,
        // a2 = (√41 − 1)/2 = 2.7016, fsg(y) = 0 → a = a2 > d → fhan = −r·sign(a) = −1.
        assert_eq!(fhan(5.0, 0.0, 1.0, 1.0), -1.0);
        assert_eq!(fhan(-5.0, 0.0, 1.0, 1.0), 1.0);
    }

    #[test]
    fn fhan_uses_fsg_of_a_not_y() {
        // r = 1, h0 = 1, d = 1; x1 = 5, x2 = −2.5: a0 = −2.5, y = 2.5 (> d, so fsg(y) = 0),
        // a1 = √(1·(1 + 20)) = √21 = 4.582576, a2 = −2.5 + (4.582576 − 1)/2 = −0.708712,
        // a = a2; |a| < d so fsg(a) = 1 and fhan = −r·a/d = 0.708712.
        // The buggy form with fsg(y) would give −r·sign(a) = +1.
        let expect = -(-2.5 + (21f64.sqrt() - 1.0) / 2.0);
        assert!((fhan(5.0, -2.5, 1.0, 1.0) - expect).abs() < 1e-12);
        assert!((expect - 0.708712).abs() < 1e-6);
    }

    #[test]
    fn fhan_is_zero_at_the_target() {
        assert_eq!(fhan(0.0, 0.0, 10.0, 0.01), 0.0);
    }

    #[test]
    fn td_tracks_a_sine_and_its_derivatives() {
        // v = sin(ωt), ω = 0.5: after the start-up, v1 ≈ sin, v2 ≈ ω cos, v4 ≈ −ω² sin.
        let p = TdParams {
            r1: 50.0,
            r2: 50.0,
            h0: 0.01,
        };
        let h = 1e-3;
        let w = 0.5;
        let mut td = TrackingDifferentiator::at(0.0);
        let (mut e0, mut e1, mut e2) = (0.0f64, 0.0f64, 0.0f64);
        for k in 0..20_000 {
            let t = k as f64 * h;
            if t > 5.0 {
                e0 = e0.max((td.value() - (w * t).sin()).abs());
                e1 = e1.max((td.rate() - w * (w * t).cos()).abs());
                e2 = e2.max((td.accel() + w * w * (w * t).sin()).abs());
            }
            td.step((w * t).sin(), &p, h);
        }
        // In its linear zone the TD is a critically damped filter with a lag of about 2·h0 =
        // 20 ms: |v1 − v| ≈ 0.02·|v̇| ≤ 0.02·0.5 = 1e-2. Stated bounds for t > 5 s:
        // |v1 − v| < 1.2e-2, |v2 − v̇| < 8e-3, |v4 − v̈| < 1e-2.
        eprintln!("TD errors {e0} {e1} {e2}");
        assert!(e0 < 1.2e-2, "value error {e0}");
        assert!(e1 < 8e-3, "rate error {e1}");
        assert!(e2 < 1e-2, "accel error {e2}");
    }

    #[test]
    fn td_reaches_a_step_without_overshoot_beyond_tolerance() {
        let p = TdParams {
            r1: 10.0,
            r2: 10.0,
            h0: 0.01,
        };
        let mut td = TrackingDifferentiator::at(0.0);
        let mut peak = 0.0f64;
        for _ in 0..5000 {
            td.step(1.0, &p, 1e-3);
            peak = peak.max(td.value());
        }
        assert!((td.value() - 1.0).abs() < 1e-6);
        assert!(peak < 1.0 + 1e-3, "overshoot {peak}");
    }

    /// The canonical formula, every term evaluated (as `fhan` was before it branched by zone).
    fn fhan_formula(x1: f64, x2: f64, r: f64, h0: f64) -> f64 {
        let d = r * h0 * h0;
        let a0 = h0 * x2;
        let y = x1 + a0;
        let a1 = libm::sqrt(d * (d + 8.0 * libm::fabs(y)));
        let a2 = a0 + sign(y) * (a1 - d) * 0.5;
        let fy = fsg(y, d);
        let a = (a0 + y) * fy + a2 * (1.0 - fy);
        let fa = fsg(a, d);
        -r * (a / d) * fa - r * sign(a) * (1.0 - fa)
    }

    /// Equal bit for bit, but for the sign of a zero (`x + 0·a2` is `+0` where `x = −0`).
    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a == 0.0 && b == 0.0)
    }

    #[test]
    fn fhan_by_zone_is_the_formula_on_the_zone_edges() {
        // r = 1, h0 = 1 → d = 1: y = x1 + x2 = ±1 exactly is the edge (fsg = 1/2); a likewise.
        for (x1, x2) in [
            (0.5, 0.5),
            (-0.5, -0.5),
            (1.0, 0.0),
            (0.0, -1.0),
            (2.0, -1.0),
            (0.25, 0.0),
        ] {
            let (ours, formula) = (fhan(x1, x2, 1.0, 1.0), fhan_formula(x1, x2, 1.0, 1.0));
            assert!(
                same(ours, formula),
                "fhan({x1}, {x2}) = {ours} vs {formula}"
            );
        }
    }

    proptest::proptest! {
        #[test]
        fn fhan_by_zone_is_the_formula(x1 in -10f64..10.0, x2 in -10f64..10.0,
                                       r in 0.1f64..1e3, h0 in 1e-3f64..0.1) {
            let (ours, formula) = (fhan(x1, x2, r, h0), fhan_formula(x1, x2, r, h0));
            proptest::prop_assert!(same(ours, formula), "{} vs {}", ours, formula);
            // Small errors, inside the linear zone, where the TD tracks.
            let (x1, x2) = (x1 * 1e-6, x2 * 1e-6);
            let (ours, formula) = (fhan(x1, x2, r, h0), fhan_formula(x1, x2, r, h0));
            proptest::prop_assert!(same(ours, formula), "{} vs {}", ours, formula);
        }
    }
}
