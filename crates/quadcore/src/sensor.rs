//! The measured pose: a sensor that adds seeded Gaussian noise and a constant bias to the true
//! pose and rates, one sample per communication step.
//!
//! Axis `i` of [`AXES`] (`x y z φ θ ψ ẋ ẏ ż φ̇ θ̇ ψ̇`) of sample `k` (the interval
//! `[t_k, t_k + h)`, counted from `k = 0`) is measured as
//!
//! `measured_i = true_i + bias_i + sigma_i · z_{12k+i}`
//!
//! where `z_0, z_1, …` is the [`Normal`] stream of `seed`: twelve deviates per sample, in axis
//! order, whatever the sigmas (so the noise on `x` does not change when the sigma of another
//! axis does). When `bias_i + sigma_i·z` is zero (in particular `sigma_i = bias_i = 0`, the
//! default) the true value is passed through as it is, bit for bit (`-0.0` stays `-0.0`).

use serde::{Deserialize, Serialize};

use crate::error::{ParamError, Rule};
use crate::noise::Normal;

/// The measured axes, in the order of the noise stream (the plant's output names).
pub const AXES: [&str; 12] = [
    "x",
    "y",
    "z",
    "phi",
    "theta",
    "psi",
    "vx",
    "vy",
    "vz",
    "phi_dot",
    "theta_dot",
    "psi_dot",
];

/// Largest allowed `sigma_i` and `|bias_i|` (SI units of the axis): far beyond any sensor, and
/// small enough that a measurement of a finite pose stays finite.
pub const LIMIT: f64 = 1e6;

/// What the sensor adds to each axis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorParams {
    /// Standard deviation of the Gaussian noise per axis (m, rad, m/s, rad/s), in `[0, LIMIT]`.
    pub sigma: [f64; 12],
    /// Constant offset per axis, in `[−LIMIT, LIMIT]`.
    pub bias: [f64; 12],
    /// Seed of the noise stream ([`Normal::from_seed`]).
    pub seed: u64,
}

impl Default for SensorParams {
    /// A perfect sensor (pass-through), seed 0.
    fn default() -> Self {
        Self {
            sigma: [0.0; 12],
            bias: [0.0; 12],
            seed: 0,
        }
    }
}

impl SensorParams {
    /// The error names the FMU variable: `sigma.<axis>` or `bias.<axis>`.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (i, axis) in AXES.iter().enumerate() {
            let s = self.sigma[i];
            if !(0.0..=LIMIT).contains(&s) {
                return Err(ParamError::new(axis, s, Rule::Range("[0, 1e6]")).in_group("sigma"));
            }
            let b = self.bias[i];
            if !(-LIMIT..=LIMIT).contains(&b) {
                return Err(ParamError::new(axis, b, Rule::Range("[-1e6, 1e6]")).in_group("bias"));
            }
        }
        Ok(())
    }
}

/// The sensor: its parameters, the noise stream and the standard deviates of the current
/// sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sensor {
    pub params: SensorParams,
    /// The stream, positioned after the current sample's deviates.
    noise: Normal,
    /// The current sample's deviates `z_{12k} … z_{12k+11}`.
    z: [f64; 12],
    /// `k`, the index of the current sample.
    sample: u64,
}

impl Default for Sensor {
    fn default() -> Self {
        Self::new(SensorParams::default())
    }
}

impl Sensor {
    /// At sample 0 of the stream of `params.seed`.
    pub fn new(params: SensorParams) -> Self {
        let mut s = Self {
            params,
            noise: Normal::from_seed(params.seed),
            z: [0.0; 12],
            sample: 0,
        };
        s.draw();
        s
    }

    /// Back to sample 0 of the stream of `params.seed` (as set now).
    pub fn restart(&mut self) {
        *self = Self::new(self.params);
    }

    fn draw(&mut self) {
        for z in &mut self.z {
            *z = self.noise.sample();
        }
    }

    /// The next sample (the next communication step).
    pub fn advance(&mut self) {
        self.draw();
        self.sample += 1;
    }

    /// The index `k` of the current sample.
    pub fn sample(&self) -> u64 {
        self.sample
    }

    /// The current sample's standard deviates, per axis.
    pub fn deviates(&self) -> &[f64; 12] {
        &self.z
    }

    /// The current sample's measurement error of axis `i`: `bias_i + sigma_i·z_i`.
    #[inline]
    pub fn error(&self, i: usize) -> f64 {
        self.params.bias[i] + self.params.sigma[i] * self.z[i]
    }

    /// The measurement of `truth` (axis order [`AXES`]) in the current sample.
    pub fn measure(&self, truth: &[f64; 12]) -> [f64; 12] {
        core::array::from_fn(|i| {
            let e = self.error(i);
            if e == 0.0 {
                truth[i]
            } else {
                truth[i] + e
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn truth(k: u64) -> [f64; 12] {
        core::array::from_fn(|i| (k as f64 * 1e-3 + i as f64).sin())
    }

    #[test]
    fn the_default_sensor_passes_the_truth_through_bit_for_bit() {
        let mut s = Sensor::default();
        let mut t = truth(3);
        t[0] = -0.0;
        t[1] = f64::MIN_POSITIVE;
        for _ in 0..100 {
            let m = s.measure(&t);
            assert_eq!(m.map(f64::to_bits), t.map(f64::to_bits));
            s.advance();
        }
    }

    #[test]
    fn measurement_is_truth_plus_bias_plus_sigma_times_the_stream() {
        let mut p = SensorParams::default();
        p.sigma[0] = 1e-3;
        p.sigma[4] = 2e-3;
        p.bias[4] = 0.5;
        p.bias[11] = -0.25;
        p.seed = 7;
        let mut s = Sensor::new(p);
        let mut stream = Normal::from_seed(7);
        for k in 0..50 {
            let t = truth(k);
            let m = s.measure(&t);
            for i in 0..12 {
                let z = stream.sample();
                let want = t[i] + (p.bias[i] + p.sigma[i] * z);
                let want = if p.bias[i] == 0.0 && p.sigma[i] == 0.0 {
                    t[i]
                } else {
                    want
                };
                assert_eq!(m[i].to_bits(), want.to_bits(), "sample {k}, axis {i}");
            }
            assert_eq!(s.sample(), k);
            s.advance();
        }
    }

    #[test]
    fn one_axis_noise_does_not_depend_on_the_other_sigmas() {
        let mut a = SensorParams {
            seed: 11,
            ..SensorParams::default()
        };
        a.sigma[0] = 1.0;
        let mut b = a;
        b.sigma[1..].fill(3.0);
        let (mut sa, mut sb) = (Sensor::new(a), Sensor::new(b));
        for _ in 0..20 {
            assert_eq!(sa.error(0).to_bits(), sb.error(0).to_bits());
            sa.advance();
            sb.advance();
        }
    }

    #[test]
    fn restart_and_copies_reproduce_the_stream_and_seeds_differ() {
        let p = SensorParams {
            sigma: [1.0; 12],
            seed: 5,
            ..SensorParams::default()
        };
        let mut s = Sensor::new(p);
        let first: [f64; 12] = *s.deviates();
        for _ in 0..10 {
            s.advance();
        }
        let mut copy = s;
        copy.advance();
        s.advance();
        assert_eq!(copy, s);
        s.restart();
        assert_eq!(*s.deviates(), first);
        assert_eq!(s.sample(), 0);
        let other = Sensor::new(SensorParams { seed: 6, ..p });
        assert!(other.deviates().iter().zip(&first).all(|(a, b)| a != b));
    }

    #[test]
    fn the_error_has_the_bias_as_mean_and_sigma_as_standard_deviation() {
        let mut p = SensorParams {
            seed: 77,
            ..SensorParams::default()
        };
        p.sigma[2] = 1e-3;
        p.bias[2] = 2e-3;
        let mut s = Sensor::new(p);
        let (n, mut sum, mut sq) = (50_000, 0.0, 0.0);
        for _ in 0..n {
            let e = s.error(2);
            sum += e;
            sq += e * e;
            s.advance();
        }
        let mean = sum / n as f64;
        let sd = (sq / n as f64 - mean * mean).sqrt();
        // 5 standard errors: 1e-3/√n ≈ 4.5e-6 on the mean, 1e-3/√(2n) ≈ 3.2e-6 on sigma.
        assert!((mean - 2e-3).abs() < 2.3e-5, "mean {mean}");
        assert!((sd - 1e-3).abs() < 1.6e-5, "sd {sd}");
    }

    #[test]
    fn validation_names_the_variable() {
        let mut p = SensorParams::default();
        assert!(p.validate().is_ok());
        p.sigma[3] = -1e-3;
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("sigma.phi = -0.001"));
        p.sigma[3] = f64::NAN;
        assert!(p.validate().is_err());
        p.sigma[3] = 0.0;
        p.bias[8] = 2e6;
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("bias.vz = 2000000"));
    }
}
