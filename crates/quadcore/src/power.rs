//! `|x|^(r/s)` for a fixed rational exponent: the kernel behind the sliding-mode laws' `sig`.
//!
//! The laws' exponents are ratios of odd integers (`m/n`, `p/q`), fixed between parameter
//! changes, so [`RationalPower`] is built once per exponent and evaluated per sample without a
//! general `pow`. With `x = 2^E·m`, `m ∈ [1, 2)`, and `E·r = k·s + j` (`0 ≤ j < s`):
//!
//! `x^(r/s) = 2^k · exp(y)`, `y = (r/s)·ln m + (j/s)·ln 2`.
//!
//! The binary exponent goes through integer arithmetic, exactly, so the error does not grow
//! with `|ln x|` as it does in `exp(a·ln x)`; `y` stays within `[0, (r/s)·ln 2 + ln 2)`.
//!
//! * `ln m = ln C_i + log1p(ρ)`, `ρ = (m − C_i)/C_i`, `C_i` the centre of the 128th of `[1, 2)`
//!   holding `m` (`m − C_i` is exact), `|ρ| ≤ 2⁻⁸`, log1p to degree 6 (truncation < 3·10⁻¹⁸).
//! * `exp(y) = 2^(K/32)·exp(ρ')`, `K = round(32·y/ln 2)`, `ρ' = y − K·ln2/32` (ln2/32 split in
//!   two so that `K·hi` is exact), `|ρ'| ≤ ln2/64`, `exp(ρ') − 1` to degree 6 (truncation
//!   < 4·10⁻¹⁸).
//!
//! Pure Rust, no FMA, no `libm` call on the normal path: linux64, win64 and the flight board
//! compute the same bits. Accuracy against `libm::pow`: relative error ≤ 1·10⁻¹⁵ over the
//! exponents and magnitudes the laws see (tests below, proptest over `r, s ≤ 31`, `x` over
//! every binade including subnormals); results that overflow are `+∞`, those that underflow
//! are rounded through `libm::scalbn`.

use crate::math::sign;
use serde::{Deserialize, Serialize};

include!(concat!(env!("OUT_DIR"), "/power_tables.rs"));

/// `ln 2 / 32` in two parts: `HI` has 21 trailing zero bits (32 significant), so `K·HI` is exact
/// for `|K| < 2²¹`.
/// (fdlibm's `ln2_hi` = 6.93147180369123816490e-01 and `ln2_lo` = 1.90821492927058770002e-10,
/// divided by 32, exactly.)
const LN2_32_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000) / 32.0;
const LN2_32_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76) / 32.0;
const LN2: f64 = core::f64::consts::LN_2;
const INV_LN2_32: f64 = 32.0 / core::f64::consts::LN_2;
/// `1.5·2⁵²`: adding and subtracting it rounds a `|t| < 2⁵¹` to the nearest integer.
const ROUND: f64 = 6_755_399_441_055_744.0;
/// `2⁵⁴`, to bring a subnormal into the normal range.
const TWO54: f64 = 18_014_398_509_481_984.0;

/// `x ↦ |x|^(r/s)`, `r ≥ 0`, `s ≥ 1` integers (the exponent need not be in lowest terms).
/// Built once per exponent: it holds `r`, `s` and the quotients the kernel needs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RationalPower {
    r: i32,
    s: i32,
    /// `r/s`.
    a: f64,
    /// `ln 2 / s`.
    ln2_s: f64,
    /// `1/s`.
    inv_s: f64,
}

impl RationalPower {
    /// The power `r/s`; `None` unless `r ≥ 0` and `s ≥ 1`.
    pub fn new(r: i32, s: i32) -> Option<Self> {
        (r >= 0 && s >= 1).then(|| Self {
            r,
            s,
            a: f64::from(r) / f64::from(s),
            ln2_s: LN2 / f64::from(s),
            inv_s: 1.0 / f64::from(s),
        })
    }

    /// A power whose every value is NaN: what an invalid exponent (a denominator below 1)
    /// stands for, so that a law built from unvalidated parameters cannot give a plausible
    /// number.
    pub const NAN: Self = Self {
        r: 1,
        s: 1,
        a: f64::NAN,
        ln2_s: f64::NAN,
        inv_s: f64::NAN,
    };

    /// The exponent `r/s` as a float.
    #[inline]
    pub fn exponent(&self) -> f64 {
        self.a
    }

    /// `(r, s)`.
    #[inline]
    pub fn ratio(&self) -> (i32, i32) {
        (self.r, self.s)
    }

    /// `|x|^(r/s)`, with `0^(r/s) = 0` for `r > 0`, `|x|^0 = 1` (as `libm::pow`), NaN for NaN
    /// and `+∞` for `±∞` (`r > 0`).
    #[inline]
    pub fn abs_pow(&self, x: f64) -> f64 {
        let ax = libm::fabs(x);
        if ax > 0.0 && ax < f64::INFINITY {
            self.finite(ax)
        } else if ax.is_nan() || self.a.is_nan() {
            f64::NAN
        } else if self.r == 0 {
            1.0
        } else {
            ax // 0 → 0, ∞ → ∞
        }
    }

    /// `sig(x, r/s) = sign(x)·|x|^(r/s)`.
    #[inline]
    pub fn sig(&self, x: f64) -> f64 {
        sign(x) * self.abs_pow(x)
    }

    /// The kernel, for finite `x > 0`.
    #[inline]
    fn finite(&self, x: f64) -> f64 {
        let (mut bits, mut e_adj) = (x.to_bits(), 0i64);
        if bits < 1 << 52 {
            bits = (x * TWO54).to_bits();
            e_adj = -54;
        }
        let e = (bits >> 52) as i64 - 1023 + e_adj;
        let frac = bits & ((1 << 52) - 1);
        let m = f64::from_bits(frac | 0x3ff0_0000_0000_0000);
        let i = (frac >> 45) as usize; // the top 7 bits of the mantissa
                                       // ln m = ln C_i + log1p(ρ).
        let rho = (m - C[i]) * INV_C[i];
        let rho2 = rho * rho;
        let log1p = rho
            + rho2
                * ((-0.5 + rho * (1.0 / 3.0)) + rho2 * ((-0.25 + rho * 0.2) + rho2 * (-1.0 / 6.0)));
        let ln_m = LN_C[i] + log1p;
        // E·r = k·s + j, exactly: k from the float quotient (|E·r| < 2⁴², so it is within one
        // of the floor), then corrected, without an integer division.
        let (r, s) = (i64::from(self.r), i64::from(self.s));
        let er = e * r;
        let q = er as f64 * self.inv_s;
        let mut k = ((q + ROUND) - ROUND) as i64;
        let mut j = er - k * s;
        let fix = i64::from(j >= s) - i64::from(j < 0);
        k += fix;
        j -= fix * s;
        let y = self.a * ln_m + j as f64 * self.ln2_s;
        // exp(y) = 2^(K/32)·exp(ρ').
        let kf = (y * INV_LN2_32 + ROUND) - ROUND;
        let kk = kf as i64;
        let rho = (y - kf * LN2_32_HI) - kf * LN2_32_LO;
        let rho2 = rho * rho;
        let expm1 = rho
            + rho2
                * ((0.5 + rho * (1.0 / 6.0))
                    + rho2 * ((1.0 / 24.0 + rho * (1.0 / 120.0)) + rho2 * (1.0 / 720.0)));
        let t = EXP2_32[(kk & 31) as usize];
        let mantissa = t + t * expm1; // in [1, 2·2^(1/64)) or so
        let n = k + (kk >> 5);
        if (-1022..=1023).contains(&n) {
            mantissa * f64::from_bits(((n + 1023) as u64) << 52)
        } else {
            // Out of the normal range (overflow to ∞, or a subnormal/zero result): rare.
            libm::scalbn(mantissa, n.clamp(-2200, 2200) as i32)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// `|x|^(r/s)` by `libm::pow`, less its two faults far from 1. It raises `x` to
    /// `fl(r/s) = (r/s)(1 + ε)`, `|ε| ≤ 2⁻⁵³`, that is `|x|^(r/s)·(1 + ε·(r/s)·ln|x|)` (1e-12 to
    /// the 11/3 gives 1.000000000000004e-44 for exactly 1e-44), and it loses up to 40 ulp on
    /// subnormal `x` (2⁻¹⁰⁷⁴ to the 1/5: 2.181508609863419e-65 for 2.1815086098634370e-65). So
    /// it is applied to `x·2^(s·t)`, within `2^(±(s/2 + 1))`, and the result scaled back by
    /// `2^(−r·t)`, which is exact: `(x·2^(s·t))^(r/s) = x^(r/s)·2^(r·t)`.
    fn reference(r: i32, s: i32, x: f64) -> (f64, f64) {
        let ax = libm::fabs(x);
        let t = (-libm::ilogb(ax) + s / 2).div_euclid(s);
        let scaled = libm::scalbn(ax, s * t);
        let a = f64::from(r) / f64::from(s);
        let value = libm::scalbn(libm::pow(scaled, a), -r * t);
        // What is left of the first fault, plus pow's < 1 ulp.
        let tolerance = a * libm::fabs(libm::log(scaled)) * f64::EPSILON / 2.0 + f64::EPSILON;
        (value, tolerance)
    }

    /// Our kernel's bound relative to the exact power: 1e-15 (≈ 4.5 ulp) up to `r/s = 3`,
    /// then growing with `r/s` (the rounding of `y = (r/s)·ln m` is `(r/s)·2⁻⁵³` absolute).
    fn tolerance(r: i32, s: i32) -> f64 {
        1e-15 * (f64::from(r) / f64::from(s) / 3.0).max(1.0)
    }

    /// Relative error of `RationalPower::new(r, s).abs_pow(x)` against [`reference`], less the
    /// reference's own uncertainty.
    fn rel_err(r: i32, s: i32, x: f64) -> f64 {
        let ours = RationalPower::new(r, s).expect("r/s").abs_pow(x);
        let (reference, tolerance) = reference(r, s, x);
        if reference == ours {
            return 0.0;
        }
        (((ours - reference) / reference).abs() - tolerance).max(0.0)
    }

    #[test]
    fn tables_are_what_build_rs_says() {
        for i in 0..128 {
            // C_i = 1 + (i + 1/2)/128: C_0 = 1.00390625, C_127 = 1.99609375.
            assert_eq!(C[i], 1.0 + (i as f64 + 0.5) / 128.0);
            assert_eq!(INV_C[i], 1.0 / C[i]);
            assert!((LN_C[i] - libm::log(C[i])).abs() <= f64::EPSILON * LN_C[i]);
        }
        assert_eq!(C[0], 1.003_906_25);
        assert_eq!(EXP2_32[0], 1.0);
        // 2^(16/32) = √2.
        assert!((EXP2_32[16] - core::f64::consts::SQRT_2).abs() <= f64::EPSILON);
    }

    #[test]
    fn ln2_split() {
        // HI has 21 trailing zero bits (|K| < 2²¹ keeps K·HI exact); HI + LO is ln 2 / 32.
        assert!(LN2_32_HI.to_bits().trailing_zeros() >= 21);
        assert_eq!(LN2_32_HI + LN2_32_LO, LN2 / 32.0);
    }

    #[test]
    fn exact_cases() {
        let p = |r, s| RationalPower::new(r, s).expect("r/s");
        // 8^(1/3) = 2, 27^(2/3) = 9, 4^(3/2) = 8, 2^(5/5) = 2, 1^(7/5) = 1.
        assert_eq!(p(1, 3).abs_pow(8.0), 2.0);
        assert_eq!(p(2, 3).abs_pow(27.0), 9.0);
        assert_eq!(p(3, 2).abs_pow(4.0), 8.0);
        assert_eq!(p(5, 5).abs_pow(2.0), 2.0);
        assert_eq!(p(7, 5).abs_pow(1.0), 1.0);
        // (2⁻³⁰)^(1/3) = 2⁻¹⁰: E·r = −30 = −10·3 + 0, so k = −10, j = 0, y = 0.
        assert_eq!(
            p(1, 3).abs_pow(libm::ldexp(1.0, -30)),
            libm::ldexp(1.0, -10)
        );
        // Where libm::pow is off by the rounding of r/s (values from mpmath at 30 digits):
        // (1e-12)^(11/3) = 1e-44 (pow: 1.000000000000004e-44);
        // (2⁻¹⁰⁷⁴)^(3/7) = 2.75545564415812636e-139 (pow: 2.7554556441581753e-139).
        assert_eq!(p(11, 3).abs_pow(1e-12), 1e-44);
        let v = p(3, 7).abs_pow(f64::from_bits(1));
        assert!((v / 2.755_455_644_158_126_5e-139 - 1.0).abs() < 1e-15);
    }

    #[test]
    fn special_values() {
        let p = RationalPower::new(2, 5).expect("2/5");
        assert_eq!(p.abs_pow(0.0), 0.0);
        assert_eq!(p.abs_pow(-0.0), 0.0);
        assert_eq!(p.sig(0.0), 0.0);
        assert!(p.abs_pow(f64::NAN).is_nan());
        assert_eq!(p.abs_pow(f64::NEG_INFINITY), f64::INFINITY);
        let one = RationalPower::new(0, 3).expect("0/3");
        assert_eq!(one.abs_pow(0.0), 1.0);
        assert_eq!(one.abs_pow(-5.0), 1.0);
        assert_eq!(RationalPower::new(-1, 3), None);
        assert_eq!(RationalPower::new(1, 0), None);
        assert!(RationalPower::NAN.abs_pow(2.0).is_nan());
        assert!(RationalPower::NAN.abs_pow(0.0).is_nan());
        // Overflow and underflow go through scalbn: 1e300^(7/5) = ∞, 1e-300^(7/5) = 0.
        let big = RationalPower::new(7, 5).expect("7/5");
        assert_eq!(big.abs_pow(1e300), f64::INFINITY);
        assert_eq!(big.abs_pow(1e-300), 0.0);
        // A subnormal result: (2⁻⁷⁶⁰)^(7/5) = 2⁻¹⁰⁶⁴.
        assert_eq!(big.abs_pow(libm::ldexp(1.0, -760)), libm::ldexp(1.0, -1064));
    }

    #[test]
    fn sig_is_odd() {
        // sig(−8, 1/3) = −2; sig(4, 3/2) = 8.
        assert_eq!(RationalPower::new(1, 3).expect("1/3").sig(-8.0), -2.0);
        assert_eq!(RationalPower::new(3, 2).expect("3/2").sig(4.0), 8.0);
    }

    /// Every exponent the laws and the tuner's search space use (odd ratios with denominators
    /// ≤ 9 and the derived `m/n − 1`, `p/q − 1`), over every binade from subnormal to 1e300.
    #[test]
    fn accurate_on_a_grid() {
        let mut worst = 0.0f64;
        for s in [1, 3, 5, 7, 9] {
            for r in 0..=20 * s {
                let mut x = f64::from_bits(1); // the smallest subnormal
                while x < 1e300 {
                    for f in [1.0, 1.1, 1.37, 1.5, 1.99] {
                        let v = x * f;
                        if reference(r, s, v).0.is_normal() {
                            worst = worst.max(rel_err(r, s, v) / tolerance(r, s));
                        }
                    }
                    x *= 3.7;
                }
            }
        }
        std::println!("worst relative error / tolerance: {worst}");
        assert!(worst <= 1.0, "worst relative error {worst} x the tolerance");
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]

        /// Any `r, s < 32`, `x` from the smallest subnormal up, in the range where `|x|^(r/s)`
        /// is a normal number (`u` places the binary exponent in it).
        #[test]
        fn matches_libm_pow(r in 0i32..32, s in 1i32..32, u in 0.0f64..1.0, mantissa in 0u64..1 << 52) {
            let a = f64::from(r) / f64::from(s);
            let span = (1000.0 / a.max(1.0)).min(1074.0);
            let e = (-span + 2.0 * span * u) as i32;
            let x = libm::scalbn(f64::from_bits(mantissa | 0x3ff0_0000_0000_0000), e);
            prop_assume!(x > 0.0 && reference(r, s, x).0.is_normal());
            prop_assert!(rel_err(r, s, x) <= tolerance(r, s), "r/s = {}/{}, x = {:e}", r, s, x);
            prop_assert!(rel_err(r, s, -x) <= tolerance(r, s));
        }

        #[test]
        fn matches_libm_pow_where_the_laws_work(r in 0i32..20, s in prop::sample::select(vec![1, 3, 5, 7, 9]),
                                                x in 1e-12f64..1e3) {
            prop_assert!(rel_err(r, s, x) <= tolerance(r, s), "r/s = {}/{}, x = {:e}", r, s, x);
        }
    }
}
