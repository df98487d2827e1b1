//! Scalar helpers with the conventions of design §1.

/// `sign(x)`: −1, 0 or +1, with **`sign(0) = 0`** (unlike `f64::signum`, which gives 1).
#[inline]
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `sig(x, a) = sign(x)·|x|^a`, real for negative `x` (where `x.powf(a)` would be NaN).
#[inline]
pub fn sig(x: f64, a: f64) -> f64 {
    sign(x) * libm::pow(libm::fabs(x), a)
}

/// `|x|^a` for `a > 0`.
#[inline]
pub fn abs_pow(x: f64, a: f64) -> f64 {
    libm::pow(libm::fabs(x), a)
}

/// Boundary-layer saturation `sat(s, δ) = clamp(s/δ, −1, 1)` (δ > 0).
#[inline]
pub fn sat(s: f64, delta: f64) -> f64 {
    (s / delta).clamp(-1.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_of_zero_is_zero() {
        assert_eq!(sign(0.0), 0.0);
        assert_eq!(sign(-0.0), 0.0);
        assert_eq!(sign(2.5), 1.0);
        assert_eq!(sign(-1e-300), -1.0);
    }

    #[test]
    fn sig_is_real_and_odd() {
        // sig(−8, 1/3) = −(8^(1/3)) = −2
        assert!((sig(-8.0, 1.0 / 3.0) + 2.0).abs() < 1e-12);
        assert_eq!(sig(0.0, 0.5), 0.0);
        // sig(4, 1.5) = 4^1.5 = 8
        assert!((sig(4.0, 1.5) - 8.0).abs() < 1e-12);
    }

    #[test]
    fn sat_clamps() {
        assert_eq!(sat(0.05, 0.1), 0.5);
        assert_eq!(sat(3.0, 0.1), 1.0);
        assert_eq!(sat(-3.0, 0.1), -1.0);
        assert_eq!(sat(0.0, 0.1), 0.0);
    }
}
