//! Non-singular fast terminal sliding-mode law, in the corrected form of design §3.
//!
//! Surface `S = e + α·sig(e, m/n) + β·sig(ė, p/q)`. With the error dynamics
//! `ë = r̈ − (b0·u + D)`, the law
//!
//! `u = (1/b0)·[r̈ − D̂ + k1·S + k2·sat(S, δ) + (q/(β·p))·sig(ė, 2 − p/q)·(1 + α(m/n)|e|^(m/n − 1))]`
//!
//! gives, with `D̂ = D`, the paper's reaching dynamics
//! `Ṡ = −β(p/q)|ė|^(p/q − 1)·(k1·S + k2·sat(S, δ))`. The paper's printed law is garbled; this
//! is the law that yields its stability proof.

use crate::error::{odd_positive, positive, ParamError, Rule};
use crate::math::sat;
use crate::power::RationalPower;
use serde::{Deserialize, Serialize};

/// Gains and exponents of the law. Symbols as in the paper.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TsmParams {
    /// `α > 0`: weight of the terminal term `sig(e, m/n)`.
    pub alpha: f64,
    /// `β > 0`: weight of the derivative term `sig(ė, p/q)`.
    pub beta: f64,
    /// `m, n`: positive odd integers, exponent `m/n ≥ p/q`.
    pub m: i32,
    pub n: i32,
    /// `p, q`: positive odd integers, `1 < p/q < 2`.
    pub p: i32,
    pub q: i32,
    /// `k1 > 0`: linear reaching gain.
    pub k1: f64,
    /// `k2 > 0`: switching gain (through the boundary layer).
    pub k2: f64,
    /// `δ > 0`: boundary-layer thickness of `sat(S, δ)`.
    pub delta: f64,
}

impl TsmParams {
    /// Check the constraints of design §3.
    pub fn validate(&self) -> Result<(), ParamError> {
        positive("alpha", self.alpha)?;
        positive("beta", self.beta)?;
        odd_positive("m", self.m)?;
        odd_positive("n", self.n)?;
        odd_positive("p", self.p)?;
        odd_positive("q", self.q)?;
        let pq = self.pq();
        if !(pq > 1.0 && pq < 2.0) {
            return Err(ParamError::new("p", pq, Rule::PqBetweenOneAndTwo));
        }
        if self.mn() < pq {
            return Err(ParamError::new("m", self.mn(), Rule::MnAtLeastPq));
        }
        positive("k1", self.k1)?;
        positive("k2", self.k2)?;
        positive("delta", self.delta)
    }

    /// `m/n`.
    #[inline]
    pub fn mn(&self) -> f64 {
        f64::from(self.m) / f64::from(self.n)
    }

    /// `p/q`.
    #[inline]
    pub fn pq(&self) -> f64 {
        f64::from(self.p) / f64::from(self.q)
    }
}

/// The law's two fractional powers, built once per exponent change:
/// `w_e = |e|^(m/n − 1)` and `w_ė = |ė|^(p/q − 1)`, from which
/// `sig(e, m/n) = e·w_e`, `sig(ė, p/q) = ė·w_ė` and `sig(ė, 2 − p/q) = ė/w_ė` (0 at `ė = 0`).
/// Two kernel evaluations per sample instead of four `pow`s.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TsmPowers {
    /// `(m, n, p, q)` the powers were built from.
    exponents: (i32, i32, i32, i32),
    /// `x ↦ |x|^((m − n)/n)`.
    e: RationalPower,
    /// `x ↦ |x|^((p − q)/q)`.
    e_dot: RationalPower,
    /// `m/n` and `p/q` ([`TsmParams::mn`], [`TsmParams::pq`]).
    mn: f64,
    pq: f64,
}

impl TsmPowers {
    /// The powers of `p`'s exponents; NaN-valued ([`RationalPower::NAN`]) where `n` or `q` is
    /// not positive, or `m < n`, `p < q` (which [`TsmParams::validate`] rejects).
    pub fn new(p: &TsmParams) -> Self {
        let power = |num: i32, den: i32| {
            num.checked_sub(den)
                .and_then(|r| RationalPower::new(r, den))
                .unwrap_or(RationalPower::NAN)
        };
        Self {
            exponents: (p.m, p.n, p.p, p.q),
            e: power(p.m, p.n),
            e_dot: power(p.p, p.q),
            mn: p.mn(),
            pq: p.pq(),
        }
    }

    /// These powers if they were built from `p`'s exponents, else `p`'s, built now.
    #[inline]
    pub fn for_params(&self, p: &TsmParams) -> Self {
        if self.exponents == (p.m, p.n, p.p, p.q) {
            *self
        } else {
            Self::new(p)
        }
    }
}

/// The law itself: stateless, evaluated from the error and its (estimated) derivative.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TerminalSlidingMode<'a> {
    pub p: &'a TsmParams,
    /// The powers of `p`'s exponents.
    pub powers: TsmPowers,
}

impl<'a> TerminalSlidingMode<'a> {
    /// The law of `p`, its powers built now.
    pub fn new(p: &'a TsmParams) -> Self {
        Self {
            p,
            powers: TsmPowers::new(p),
        }
    }

    /// The law of `p` with `powers` built earlier (rebuilt if they are not `p`'s).
    #[inline]
    pub fn with_powers(p: &'a TsmParams, powers: &TsmPowers) -> Self {
        Self {
            p,
            powers: powers.for_params(p),
        }
    }

    /// `(S, w_ė)`: the surface and `|ė|^(p/q − 1)`, and `w_e = |e|^(m/n − 1)`.
    #[inline]
    fn surface_and_powers(&self, e: f64, e_dot: f64) -> (f64, f64, f64) {
        let p = self.p;
        let w_e = self.powers.e.abs_pow(e);
        let w_ed = self.powers.e_dot.abs_pow(e_dot);
        // sig(e, m/n) = sign(e)·|e|·|e|^(m/n − 1) = e·w_e, and likewise for ė.
        (e + p.alpha * (e * w_e) + p.beta * (e_dot * w_ed), w_e, w_ed)
    }

    /// Sliding variable `S = e + α·sig(e, m/n) + β·sig(ė, p/q)`.
    #[inline]
    pub fn surface(&self, e: f64, e_dot: f64) -> f64 {
        self.surface_and_powers(e, e_dot).0
    }

    /// The feedback acceleration `k1·S + k2·sat(S, δ) + (q/(βp))·sig(ė, 2 − p/q)·(1 + α(m/n)|e|^(m/n−1))`
    /// (what `b0·u` adds on top of `r̈ − D̂`), and `S`.
    #[inline]
    pub fn feedback(&self, e: f64, e_dot: f64) -> (f64, f64) {
        let p = self.p;
        let (mn, pq) = (self.powers.mn, self.powers.pq);
        let (s, w_e, w_ed) = self.surface_and_powers(e, e_dot);
        let reach = p.k1 * s + p.k2 * sat(s, p.delta);
        // sig(ė, 2 − p/q) = sign(ė)·|ė|/|ė|^(p/q − 1) = ė/w_ė; w_ė > 0 wherever ė ≠ 0.
        let sig_2_pq = if e_dot == 0.0 { 0.0 } else { e_dot / w_ed };
        let equiv = (1.0 / (p.beta * pq)) * sig_2_pq * (1.0 + p.alpha * mn * w_e);
        (reach + equiv, s)
    }

    /// Control `u = (1/b0)·[r̈ − D̂ + feedback]`; returns `(u, S)`.
    #[inline]
    pub fn control(&self, e: f64, e_dot: f64, ref_dd: f64, d_hat: f64, b0: f64) -> (f64, f64) {
        let (a, s) = self.feedback(e, e_dot);
        ((ref_dd - d_hat + a) / b0, s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn attitude() -> TsmParams {
        TsmParams {
            alpha: 0.07,
            beta: 0.06,
            m: 5,
            n: 3,
            p: 7,
            q: 5,
            k1: 40.0,
            k2: 3.0,
            delta: 0.05,
        }
    }

    #[test]
    fn law_by_hand() {
        // α = β = 1, m/n = p/q = 5/3, k1 = 0.2, k2 = 1, δ = 0.1; e = 1, ė = 1:
        // S = 1 + 1 + 1 = 3; sat = 1; reach = 0.2·3 + 1 = 1.6;
        // equiv = (3/5)·sig(1, 1/3)·(1 + 5/3·1) = 0.6·(8/3) = 1.6; feedback = 3.2.
        // u = (r̈ − D̂ + 3.2)/b0 with r̈ = 0.5, D̂ = 0.1, b0 = 0.5 → (0.5 − 0.1 + 3.2)/0.5 = 7.2.
        let p = TsmParams {
            alpha: 1.0,
            beta: 1.0,
            m: 5,
            n: 3,
            p: 5,
            q: 3,
            k1: 0.2,
            k2: 1.0,
            delta: 0.1,
        };
        let (u, s) = TerminalSlidingMode::new(&p).control(1.0, 1.0, 0.5, 0.1, 0.5);
        assert!((s - 3.0).abs() < 1e-12);
        assert!((u - 7.2).abs() < 1e-12);
    }

    #[test]
    fn closed_loop_s_dot_matches_the_reaching_law() {
        // With exact estimates, ë = r̈ − b0·u − D = −feedback. Compare dS/dt by a central
        // difference along ė, ë with −β(p/q)|ė|^(p/q−1)(k1·S + k2·sat(S, δ)).
        let p = attitude();
        let law = TerminalSlidingMode::new(&p);
        for &(e, ed) in &[(0.3, 0.2), (-0.1, 0.5), (0.02, -0.3), (-0.4, -0.05)] {
            let (a, s) = law.feedback(e, ed);
            let edd = -a;
            let dt = 1e-7;
            let s_plus = law.surface(e + ed * dt, ed + edd * dt);
            let s_minus = law.surface(e - ed * dt, ed - edd * dt);
            let s_dot = (s_plus - s_minus) / (2.0 * dt);
            let pq = p.pq();
            let expect =
                -p.beta * pq * ed.abs().powf(pq - 1.0) * (p.k1 * s + p.k2 * sat(s, p.delta));
            assert!(
                (s_dot - expect).abs() < 1e-5 * (1.0 + expect.abs()),
                "e={e} ed={ed}: {s_dot} vs {expect}"
            );
        }
    }

    #[test]
    fn finite_for_negative_errors_and_zero_rate() {
        let p = attitude();
        let law = TerminalSlidingMode::new(&p);
        for &(e, ed) in &[
            (-1.0, 0.0),
            (0.0, 0.0),
            (-0.5, -2.0),
            (1e-300, -1e-300),
            (0.0, -1.0),
        ] {
            let (u, s) = law.control(e, ed, 0.0, 0.0, 0.8);
            assert!(u.is_finite() && s.is_finite(), "e={e} ed={ed}");
        }
        assert_eq!(law.control(0.0, 0.0, 0.0, 0.0, 0.8).0, 0.0);
    }

    #[test]
    fn paper_attitude_exponents_are_rejected_with_the_reason() {
        let mut p = attitude();
        (p.m, p.n, p.p, p.q) = (7, 3, 7, 3);
        let e = p.validate().unwrap_err();
        assert_eq!(e.rule, Rule::PqBetweenOneAndTwo);
        let msg = std::format!("{e}");
        assert!(msg.contains("p/q < 2") && msg.contains("singular"), "{msg}");
    }

    #[test]
    fn other_rules() {
        let ok = attitude();
        assert!(ok.validate().is_ok());
        let mut p = ok;
        p.q = 4;
        assert_eq!(p.validate().unwrap_err().rule, Rule::OddPositiveInteger);
        let mut p = ok;
        (p.m, p.n) = (9, 7); // 9/7 < 7/5
        assert_eq!(p.validate().unwrap_err().rule, Rule::MnAtLeastPq);
        let mut p = ok;
        (p.p, p.q) = (3, 3);
        assert_eq!(p.validate().unwrap_err().rule, Rule::PqBetweenOneAndTwo);
        let mut p = ok;
        p.k2 = 0.0;
        assert_eq!(p.validate().unwrap_err().rule, Rule::Positive);
        let mut p = ok;
        p.delta = f64::NAN;
        assert_eq!(p.validate().unwrap_err().name, "delta");
    }

    proptest! {
        #[test]
        fn finite_outputs_for_finite_inputs(e in -1e3f64..1e3, ed in -1e3f64..1e3, r in -10f64..10.0, d in -10f64..10.0) {
            let p = attitude();
            let (u, s) = TerminalSlidingMode::new(&p).control(e, ed, r, d, 0.8);
            prop_assert!(u.is_finite() && s.is_finite());
        }

        #[test]
        fn feedback_is_odd(e in -10f64..10.0, ed in -10f64..10.0) {
            let p = attitude();
            let law = TerminalSlidingMode::new(&p);
            let (a, s) = law.feedback(e, ed);
            let (an, sn) = law.feedback(-e, -ed);
            prop_assert!((a + an).abs() <= 1e-9 * (1.0 + a.abs()));
            prop_assert!((s + sn).abs() <= 1e-12 * (1.0 + s.abs()));
        }
    }
}
