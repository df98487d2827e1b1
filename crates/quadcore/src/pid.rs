//! PID law of the PID-PID baseline, with derivative on the measured rate and anti-windup.

use crate::error::{non_negative, positive, ParamError};
use serde::{Deserialize, Serialize};

/// PID gains of one channel, in acceleration units (the channel divides by `b0`):
/// `u = (r̈ + kp·e + ki·∫e + kd·ė)/b0` with `ė = ṙ − (measured rate)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PidParams {
    /// `kp`, 1/s².
    pub kp: f64,
    /// `ki`, 1/s³.
    pub ki: f64,
    /// `kd`, 1/s.
    pub kd: f64,
    /// Anti-windup clamp on `|ki·∫e|`, in acceleration units.
    pub i_limit: f64,
}

impl PidParams {
    /// Gains that put all three closed-loop poles of `ë = −(kp·e + ki·∫e + kd·ė)` at `−ω`:
    /// `(s + ω)³ → kd = 3ω, kp = 3ω², ki = ω³`.
    pub fn triple_pole(omega: f64, i_limit: f64) -> Self {
        Self {
            kp: 3.0 * omega * omega,
            ki: omega * omega * omega,
            kd: 3.0 * omega,
            i_limit,
        }
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        non_negative("pid.kp", self.kp)?;
        non_negative("pid.ki", self.ki)?;
        non_negative("pid.kd", self.kd)?;
        positive("pid.i_limit", self.i_limit)
    }
}

/// The integrator state of one PID channel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Pid {
    /// `ki·∫e dt`, acceleration units (stored after the gain so that retuning `ki` does not
    /// kick the output).
    pub integral: f64,
}

impl Pid {
    /// Feedback acceleration `kp·e + ki·∫e + kd·ė`.
    #[inline]
    pub fn feedback(&self, e: f64, e_dot: f64, p: &PidParams) -> f64 {
        p.kp * e + self.integral + p.kd * e_dot
    }

    /// Integrate `e` over `h`. Anti-windup: conditional integration (no integration while the
    /// actuator is saturated in the direction `e` pushes) plus the clamp `|ki·∫e| ≤ i_limit`.
    /// `saturation` is the applied minus the commanded control (0 when unsaturated).
    pub fn step(&mut self, e: f64, saturation: f64, p: &PidParams, h: f64) {
        // Saturated from above (applied < commanded) and e > 0 would push further: freeze.
        let pushes_into_limit = (saturation < 0.0 && e > 0.0) || (saturation > 0.0 && e < 0.0);
        if !pushes_into_limit {
            self.integral = (self.integral + p.ki * e * h).clamp(-p.i_limit, p.i_limit);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triple_pole_gains() {
        // ω = 2: kd = 6, kp = 12, ki = 8.
        let p = PidParams::triple_pole(2.0, 1.0);
        assert_eq!((p.kp, p.ki, p.kd), (12.0, 8.0, 6.0));
    }

    #[test]
    fn integrates_and_clamps() {
        let p = PidParams {
            kp: 1.0,
            ki: 2.0,
            kd: 0.5,
            i_limit: 0.3,
        };
        let mut pid = Pid::default();
        pid.step(1.0, 0.0, &p, 0.1); // 2·1·0.1 = 0.2
        assert!((pid.integral - 0.2).abs() < 1e-15);
        // feedback = 1·0.5 + 0.2 + 0.5·(−1) = 0.2
        assert!((pid.feedback(0.5, -1.0, &p) - 0.2).abs() < 1e-15);
        pid.step(1.0, 0.0, &p, 0.1); // would be 0.4, clamped to 0.3
        assert_eq!(pid.integral, 0.3);
    }

    #[test]
    fn conditional_integration_freezes_when_saturated() {
        let p = PidParams::triple_pole(1.0, 10.0);
        let mut pid = Pid::default();
        pid.step(1.0, -0.5, &p, 0.1); // saturated high, e > 0: frozen
        assert_eq!(pid.integral, 0.0);
        pid.step(-1.0, -0.5, &p, 0.1); // e < 0 unwinds
        assert!(pid.integral < 0.0);
    }
}
