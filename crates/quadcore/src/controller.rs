//! The four-channel controller: X→θ and Y→φ cascades, altitude, yaw (design §3).
//!
//! Per channel `c ∈ {x, y, z, φ, θ, ψ}`: a cascaded TD gives the smoothed reference `v1`, its rate
//! `v2` and acceleration `v4`; a linear ESO estimates the channel's position, rate and lumped
//! disturbance; a law maps `e = v1 − y`, `ė` and `D̂` to the channel's control. The position laws
//! give virtual forces `(ux, uy, uz)`, which are limited (thrust and tilt) and inverted exactly
//! into thrust `f` and desired angles `φd, θd`, the references of the attitude channels. The ESOs
//! see the control actually applied: the limited torques and, for positions, the realised force
//! `R(φ, θ, ψ measured)·e3·f`.
//!
//! The controller is a sampled-data block. [`Controller::output`] maps the reference and
//! measurement at a sample to the command held until the next sample (it does not change the
//! state); [`Controller::advance`] then moves the TD, ESO and integrator states one step on.

use crate::error::{positive, ParamError, Rule};
use crate::eso::{Discretisation, Eso, EsoParams};
use crate::mixer::Mixer;
use crate::pid::{Pid, PidParams};
use crate::td::{TdParams, TrackingDifferentiator};
use crate::tsm::{TerminalSlidingMode, TsmParams, TsmPowers};
use nalgebra::Vector4;
use serde::{Deserialize, Serialize};

/// The six channels, in the order used by every per-channel array.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    X = 0,
    Y = 1,
    Z = 2,
    Phi = 3,
    Theta = 4,
    Psi = 5,
}

impl Channel {
    pub const ALL: [Channel; 6] = [
        Channel::X,
        Channel::Y,
        Channel::Z,
        Channel::Phi,
        Channel::Theta,
        Channel::Psi,
    ];

    /// The FMU name prefix (`x`, `y`, `z`, `phi`, `theta`, `psi`).
    pub const fn name(self) -> &'static str {
        match self {
            Channel::X => "x",
            Channel::Y => "y",
            Channel::Z => "z",
            Channel::Phi => "phi",
            Channel::Theta => "theta",
            Channel::Psi => "psi",
        }
    }
}

/// Which law closes the loops. All four share the TDs, the limits and the inversion.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ControllerKind {
    /// 1 — the paper's composite law: TD + ESO + NFTSMC. Reads pose only (ė from the ESO).
    Cgnftsmc,
    /// 2 — NFTSMC without ESO: ė from the measured rates, `D̂ = 0`.
    Nftsmc,
    /// 3 — ADRC: `u = (r̈ + kp·e + kd·ė̂ − D̂)/b0`, `kp = ωc²`, `kd = 2ωc`. Reads pose only.
    PdEso,
    /// 4 — PID-PID with derivative on the measured rates and anti-windup.
    PidPid,
}

impl ControllerKind {
    pub fn code(self) -> i32 {
        match self {
            ControllerKind::Cgnftsmc => 1,
            ControllerKind::Nftsmc => 2,
            ControllerKind::PdEso => 3,
            ControllerKind::PidPid => 4,
        }
    }
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            1 => Some(ControllerKind::Cgnftsmc),
            2 => Some(ControllerKind::Nftsmc),
            3 => Some(ControllerKind::PdEso),
            4 => Some(ControllerKind::PidPid),
            _ => None,
        }
    }
    /// Whether the law uses the ESO's rate and disturbance estimates (and never the measured rates).
    pub fn uses_eso(self) -> bool {
        matches!(self, ControllerKind::Cgnftsmc | ControllerKind::PdEso)
    }
}

/// Everything one channel needs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChannelParams {
    pub td: TdParams,
    pub eso: EsoParams,
    pub tsm: TsmParams,
    /// PD+ESO controller bandwidth `ωc`, rad/s.
    pub omega_c: f64,
    pub pid: PidParams,
}

impl ChannelParams {
    pub fn validate(&self) -> Result<(), ParamError> {
        self.td.validate()?;
        self.eso.validate()?;
        self.tsm.validate()?;
        positive("omega_c", self.omega_c)?;
        self.pid.validate()
    }
}

/// Actuator limits applied by the controller (the ESOs see the limited values).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Limits {
    /// Thrust range, N (`thrust_min > 0` keeps the inversion defined).
    pub thrust_min: f64,
    pub thrust_max: f64,
    /// Largest tilt of the thrust vector from vertical, rad.
    pub tilt_max: f64,
    /// `|τx|, |τy|, |τz|` limits, N·m.
    pub torque_max: [f64; 3],
}

/// Controller parameters. Defaults: paper Table 2 with design §3's corrections; see
/// [`ControllerParams::default`] for each choice the paper leaves open.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerParams {
    pub kind: ControllerKind,
    pub channels: [ChannelParams; 6],
    /// Nominal mass for the gravity feed-forward, kg.
    pub mass: f64,
    pub g: f64,
    /// Feed `m·g` forward in `uz` (the z ESO is then fed `uz − m·g`, so `D̂z` starts near its
    /// steady state). Default on.
    pub gravity_ff: bool,
    /// Invert the virtual force at the measured yaw ψ (true) instead of the smoothed reference
    /// ψd (false, the default: design §3). With ψd, a yaw error turns the thrust direction away from the
    /// one the position laws asked for — by the whole error when the allocation has cut yaw
    /// (last priority) during a saturated manoeuvre; with the measured ψ the inversion is exact
    /// for the heading the vehicle has.
    pub invert_at_measured_yaw: bool,
    pub eso_method: Discretisation,
    /// Start every TD at the first measurement (default) rather than at the first reference.
    pub td_start_at_measurement: bool,
    pub limits: Limits,
    /// Mixer used to turn `(f, τ)` into the rotor-speed outputs.
    pub mixer: Mixer,
    /// Rotor speed limit of the mixer outputs, rad/s.
    pub omega_max: f64,
    /// Lowest rotor speed (used by the allocation), rad/s.
    pub omega_min: f64,
    /// Saturation-aware allocation ([`Mixer::allocate`]): the outputs `thrust`, `τ` become what
    /// rotors inside `[omega_min, omega_max]` deliver (roll/pitch first, then thrust, yaw last)
    /// and the ESOs and PID anti-windup see those. Off (the paper's ideal actuators): `(f, τ)`
    /// are output as the laws ask, the rotor speeds only clipped.
    pub allocation: bool,
    /// Motor time constant the allocation assumes, s (0: rotors follow at once). With it, the
    /// controller tracks its estimate of the rotor speeds (exact first-order lag) and feeds the
    /// ESOs what those deliver.
    pub motor_tau: f64,
}

fn position_channel(k1: f64, r1: f64) -> ChannelParams {
    ChannelParams {
        // TD: r1 bounds the smoothed reference's acceleration, r2 = 10·r1 its jerk; h0 = 2 ms
        // keeps the lag small (≈ 2·h0·c in the linear zone, c²/(2·r1) outside it).
        td: TdParams {
            r1,
            r2: 10.0 * r1,
            h0: 0.002,
        },
        eso: EsoParams {
            omega_o: 25.0,
            b0: 0.5,
        },
        tsm: TsmParams {
            alpha: 1.0,
            beta: 1.0,
            // Paper Table 2 has p/q = 5/3: its sig(ė, 1/3) term drives a 10 Hz roll/pitch torque
            // limit cycle through the cascade; 7/5 (sig(ė, 3/5)) does not.
            m: 5,
            n: 3,
            p: 7,
            q: 5,
            k1,
            k2: 1.0,
            delta: 0.05,
        },
        omega_c: 4.0,
        pid: PidParams::triple_pole(3.0, 4.0),
    }
}

fn attitude_channel(k1: f64, omega_o: f64, b0: f64, r1: f64, h0: f64) -> ChannelParams {
    ChannelParams {
        td: TdParams {
            r1,
            r2: 10.0 * r1,
            h0,
        },
        eso: EsoParams { omega_o, b0 },
        tsm: TsmParams {
            alpha: 0.07,
            beta: 0.06,
            // The paper's 7/3 breaks 1 < p/q < 2: m/n = 5/3, p/q = 7/5 instead.
            m: 5,
            n: 3,
            p: 7,
            q: 5,
            k1,
            k2: 3.0,
            delta: 0.05,
        },
        omega_c: 20.0,
        pid: PidParams::triple_pole(8.0, 4.0),
    }
}

impl Default for ControllerParams {
    /// Paper Table 2 with valid exponents (attitude m/n = 5/3, p/q = 7/5; positions p/q = 7/5),
    /// and these choices of ours (`tuning/paper-table2.json` restores the paper's position 5/3 and
    /// our earlier TDs):
    /// - TDs (r2 = 10·r1, all start at the first measurement): x, y, z r1 = 30 m/s², h0 = 2 ms;
    ///   φ, θ r1 = 200 rad/s², h0 = 30 ms; ψ r1 = 4 rad/s², h0 = 5 ms. The fhan TD lags a target
    ///   moving at speed c by ≈ 2·h0·c inside its linear zone and ≈ c²/(2·r1) outside it: 2 mm
    ///   and 4 mm for the helix's 0.5 m/s. The attitude TDs are slower on purpose: each position
    ///   TD crosses the edge of its linear zone (|x1 + h0·x2| = r1·h0², where fhan's slope
    ///   changes) a few times per helix turn, which puts a kink in its acceleration output v4;
    ///   that kink reaches φd, θd through the inversion, and an attitude TD with h0 = 5 ms (a
    ///   200 rad/s double differentiator) turned each one into a ±25 N·m torque burst. With
    ///   h0 = 30 ms the bursts are gone (chatter ≤ 0.02 N·m per step for all four laws).
    /// - δ = 0.05 on every channel.
    /// - ZOH ESOs, gravity feed-forward on.
    /// - Limits: thrust 2–40 N (a thrust-to-weight of 2), tilt 35° (on the command), torques
    ///   1000 N·m: the paper's actuators are ideal, and with its inertias (≈40× a real 2 kg
    ///   quadrotor) any realistic torque limit saturates the attitude loops during the start-up;
    ///   rotor-speed mode of the plant is the realism option.
    /// - PD+ESO: ωc = 4 rad/s (positions), 20 rad/s (attitude); PID-PID: triple pole at 3 rad/s
    ///   (positions) and 8 rad/s (attitude), integrators clamped at 4 m/s² or rad/s². Both come
    ///   from a one-parameter sweep per loop on the paper scenario minimising the summed ISE
    ///   (`cargo run --release -p quadcore --features std --example paper`).
    fn default() -> Self {
        Self {
            kind: ControllerKind::Cgnftsmc,
            channels: [
                position_channel(0.2, 30.0),
                position_channel(0.4, 30.0),
                position_channel(1.0, 30.0),
                attitude_channel(40.0, 50.0, 0.8, 200.0, 0.03),
                attitude_channel(40.0, 50.0, 0.8, 200.0, 0.03),
                attitude_channel(15.0, 20.0, 0.4, 4.0, 0.005),
            ],
            mass: 2.0,
            g: 9.81,
            gravity_ff: true,
            invert_at_measured_yaw: false,
            eso_method: Discretisation::Zoh,
            td_start_at_measurement: true,
            limits: Limits {
                thrust_min: 2.0,
                thrust_max: 40.0,
                tilt_max: 35f64.to_radians(),
                torque_max: [1000.0; 3],
            },
            mixer: Mixer::default(),
            omega_max: 1500.0,
            omega_min: 0.0,
            allocation: false,
            motor_tau: 0.0,
        }
    }
}

impl ControllerParams {
    /// Check every rule of design §3; the error names the parameter (`theta.p`, `limits.tilt_max`…).
    pub fn validate(&self) -> Result<(), ParamError> {
        for c in Channel::ALL {
            self.channels[c as usize]
                .validate()
                .map_err(|e| e.in_group(c.name()))?;
        }
        positive("mass", self.mass)?;
        positive("g", self.g)?;
        let l = &self.limits;
        let lim = |e: ParamError| e.in_group("limits");
        positive("thrust_min", l.thrust_min).map_err(lim)?;
        positive("thrust_max", l.thrust_max).map_err(lim)?;
        if l.thrust_min >= l.thrust_max {
            return Err(lim(ParamError::new(
                "thrust_min",
                l.thrust_min,
                Rule::Ordered("thrust_min < thrust_max"),
            )));
        }
        if !(l.tilt_max > 0.0 && l.tilt_max < core::f64::consts::FRAC_PI_2) {
            return Err(lim(ParamError::new(
                "tilt_max",
                l.tilt_max,
                Rule::Range("(0, pi/2) rad"),
            )));
        }
        const TAU: [&str; 3] = ["torque_max_x", "torque_max_y", "torque_max_z"];
        for (n, v) in TAU.iter().zip(l.torque_max) {
            positive(n, v).map_err(lim)?;
        }
        positive("l", self.mixer.l)?;
        positive("C_T", self.mixer.c_t)?;
        positive("C_M", self.mixer.c_m)?;
        positive("omega_max", self.omega_max)?;
        crate::error::non_negative("omega_min", self.omega_min)?;
        if self.omega_min >= self.omega_max {
            return Err(ParamError::new(
                "omega_min",
                self.omega_min,
                Rule::Ordered("omega_min < omega_max"),
            ));
        }
        crate::error::non_negative("motor_tau", self.motor_tau)
    }

    /// Check that the ESO discretisation is stable at communication step `h`.
    pub fn validate_step(&self, h: f64) -> Result<(), ParamError> {
        for c in Channel::ALL {
            self.channels[c as usize]
                .eso
                .validate_step(self.eso_method, h)
                .map_err(|e| e.in_group(c.name()))?;
        }
        Ok(())
    }
}

/// What the controller measures. The CGNFTSMC and PD+ESO laws never read `vel` or `rate`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Measurement {
    /// `[x, y, z]`, m.
    pub pos: [f64; 3],
    /// `[φ, θ, ψ]`, rad.
    pub att: [f64; 3],
    /// `[ẋ, ẏ, ż]`, m/s.
    pub vel: [f64; 3],
    /// `[φ̇, θ̇, ψ̇]`, rad/s.
    pub rate: [f64; 3],
}

impl Measurement {
    /// From the plant's output order `[x, y, z, φ, θ, ψ, ẋ, ẏ, ż, φ̇, θ̇, ψ̇]`.
    pub fn from_plant(o: &[f64; 12]) -> Self {
        Self {
            pos: [o[0], o[1], o[2]],
            att: [o[3], o[4], o[5]],
            vel: [o[6], o[7], o[8]],
            rate: [o[9], o[10], o[11]],
        }
    }
    /// Channel `i`'s measured position/angle.
    #[inline]
    fn y(&self, i: usize) -> f64 {
        if i < 3 {
            self.pos[i]
        } else {
            self.att[i - 3]
        }
    }
    /// Channel `i`'s measured rate.
    #[inline]
    fn y_dot(&self, i: usize) -> f64 {
        if i < 3 {
            self.vel[i]
        } else {
            self.rate[i - 3]
        }
    }
}

/// The raw reference: `[x, y, z]` (m) and `ψ` (rad). Its derivatives come from the TDs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    pub pos: [f64; 3],
    pub psi: f64,
}

/// The command for one sample and what produced it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Output {
    /// Total thrust `f`, N.
    pub thrust: f64,
    /// `[τx, τy, τz]`, N·m.
    pub tau: [f64; 3],
    /// Rotor speeds from the mixer, rad/s.
    pub omega: [f64; 4],
    pub phi_d: f64,
    pub theta_d: f64,
    /// Per channel the ESO estimate used at this sample `[ẑ1, ẑ2, ẑ3]`.
    pub eso: [[f64; 3]; 6],
    /// Per channel the sliding variable `S` (computed for every law, as a diagnostic).
    pub s: [f64; 6],
    /// Per channel the tracking error `e = v1 − y`.
    pub e: [f64; 6],
    /// The commanded virtual forces `(ux, uy, uz)` before limits, N.
    pub virtual_force: [f64; 3],
    /// Per channel the control the ESO is fed: realised `R·e3·f` (minus `m·g` on z with the
    /// feed-forward) and the limited torques.
    pub applied: [f64; 6],
    /// Per channel limited minus commanded control (0 when not saturated).
    pub saturation: [f64; 6],
    /// What each channel's TD tracks at this sample: `x_ref, y_ref, z_ref, φd, θd, ψ_ref`.
    pub target: [f64; 6],
}

/// One channel's state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ChannelState {
    pub td: TrackingDifferentiator,
    pub eso: Eso,
    pub pid: Pid,
}

/// The full controller: parameters and all state (serializable; no allocation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    pub params: ControllerParams,
    pub channels: [ChannelState; 6],
    /// Estimated rotor speeds (with `allocation` and `motor_tau > 0`), rad/s.
    pub rotor: [f64; 4],
    /// False until the first [`Controller::advance`]: the states are then initialised from
    /// that sample (TDs and ESOs at the measurement).
    pub started: bool,
    /// The pose `[x, y, z, φ, θ, ψ]` measured at the last [`Controller::advance`], to detect a
    /// frozen measurement ([`Controller::effective_measurement`]).
    pub last_pose: [f64; 6],
    /// Each channel's sliding-mode powers, built from `params` by [`Controller::new`] and
    /// [`Controller::rebuild`]; a channel whose exponents changed since builds its own per
    /// sample (correct, slower) until the next rebuild.
    powers: [TsmPowers; 6],
}

impl Default for Controller {
    fn default() -> Self {
        Self::new(ControllerParams::default())
    }
}

/// Limit the virtual force: `uz ∈ [f_min, f_max]`, then the horizontal part to the tilt limit
/// and to what `f_max` leaves.
fn limit_force(u: [f64; 3], l: &Limits) -> [f64; 3] {
    let uz = u[2].clamp(l.thrust_min, l.thrust_max);
    let h_tilt = uz * libm::tan(l.tilt_max);
    let h_thrust = libm::sqrt((l.thrust_max * l.thrust_max - uz * uz).max(0.0));
    let h_max = h_tilt.min(h_thrust);
    let h = libm::hypot(u[0], u[1]);
    let k = if h > h_max { h_max / h } else { 1.0 };
    [u[0] * k, u[1] * k, uz]
}

/// Exact inversion of `u = R(φd, θd, ψd)·e3·f`:
/// `f = ‖u‖`, `θd = atan2(ux cψd + uy sψd, uz)`, `φd = asin((ux sψd − uy cψd)/f)`.
pub fn invert(u: [f64; 3], psi_d: f64) -> (f64, f64, f64) {
    let f = libm::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    let (s, c) = libm::sincos(psi_d);
    let theta = libm::atan2(u[0] * c + u[1] * s, u[2]);
    let phi = libm::asin(((u[0] * s - u[1] * c) / f).clamp(-1.0, 1.0));
    (f, phi, theta)
}

/// `R(φ, θ, ψ)·e3·f`: the force the thrust produces in the inertial frame.
pub fn thrust_force(f: f64, phi: f64, theta: f64, psi: f64) -> [f64; 3] {
    let (sf, cf) = libm::sincos(phi);
    let (st, ct) = libm::sincos(theta);
    let (ss, cs) = libm::sincos(psi);
    [
        (cf * st * cs + sf * ss) * f,
        (cf * st * ss - sf * cs) * f,
        cf * ct * f,
    ]
}

impl Controller {
    pub fn new(params: ControllerParams) -> Self {
        Self {
            params,
            channels: [ChannelState::default(); 6],
            rotor: [0.0; 4],
            started: false,
            last_pose: [0.0; 6],
            powers: core::array::from_fn(|i| TsmPowers::new(&params.channels[i].tsm)),
        }
    }

    /// Rebuild what is derived from `params` (the sliding-mode powers): call after changing
    /// `params`' exponents, as the FMU does when parameters are applied.
    pub fn rebuild(&mut self) {
        for (w, c) in self.powers.iter_mut().zip(&self.params.channels) {
            *w = TsmPowers::new(&c.tsm);
        }
    }

    /// The states the first sample starts from.
    fn initial_channels(&self, r: &Reference, y: &Measurement) -> [ChannelState; 6] {
        let mut ch = [ChannelState::default(); 6];
        for (i, c) in ch.iter_mut().enumerate() {
            let yi = y.y(i);
            let td0 = if self.params.td_start_at_measurement {
                yi
            } else {
                match i {
                    0..=2 => r.pos[i],
                    5 => r.psi,
                    _ => yi, // φd, θd are not known before the first sample
                }
            };
            c.td = TrackingDifferentiator::at(td0);
            c.eso = Eso::at(yi);
        }
        ch
    }

    /// The law of channel `i`: returns `(u, S, e)`, `u` in the channel's input units.
    #[inline]
    fn law(&self, st: &ChannelState, i: usize, y: &Measurement, est: &[f64; 3]) -> (f64, f64, f64) {
        let cp = &self.params.channels[i];
        let kind = self.params.kind;
        let e = st.td.value() - y.y(i);
        let (e_dot, d_hat) = if kind.uses_eso() {
            (st.td.rate() - est[1], est[2])
        } else {
            (st.td.rate() - y.y_dot(i), 0.0)
        };
        let tsm = TerminalSlidingMode::with_powers(&cp.tsm, &self.powers[i]);
        let (feedback, s) = match kind {
            ControllerKind::Cgnftsmc | ControllerKind::Nftsmc => tsm.feedback(e, e_dot),
            ControllerKind::PdEso => (
                cp.omega_c * cp.omega_c * e + 2.0 * cp.omega_c * e_dot,
                tsm.surface(e, e_dot),
            ),
            ControllerKind::PidPid => (st.pid.feedback(e, e_dot, &cp.pid), tsm.surface(e, e_dot)),
        };
        ((st.td.accel() - d_hat + feedback) / cp.eso.b0, s, e)
    }

    /// Whether `y`'s pose is the last sample's bit for bit: a held measurement (a sensor
    /// dropout the master bridges by repeating the last value). A flying vehicle's pose never
    /// repeats exactly; one at exact rest does, and then the ESOs' predictions equal it.
    pub fn measurement_frozen(&self, y: &Measurement) -> bool {
        let pose = [y.pos[0], y.pos[1], y.pos[2], y.att[0], y.att[1], y.att[2]];
        self.started
            && pose
                .iter()
                .zip(&self.last_pose)
                .all(|(a, b)| a.to_bits() == b.to_bits())
    }

    /// The measurement the laws and the ESOs use: `y`, or while it is frozen
    /// ([`Controller::measurement_frozen`]) each channel's ESO prediction `ẑ1` (pose) and `ẑ2`
    /// (rates). The observers then run open loop on the control actually applied (their
    /// innovation is 0) and every law on their prediction, instead of integrating a growing
    /// error against a pose that no longer moves (0.5 s of that flung the vehicle tens of
    /// metres away). Identical to `y` whenever the pose changed.
    pub fn effective_measurement(&self, y: &Measurement) -> Measurement {
        if !self.measurement_frozen(y) {
            return *y;
        }
        let z = |i: usize| self.channels[i].eso.z;
        Measurement {
            pos: [z(0)[0], z(1)[0], z(2)[0]],
            att: [z(3)[0], z(4)[0], z(5)[0]],
            vel: [z(0)[1], z(1)[1], z(2)[1]],
            rate: [z(3)[1], z(4)[1], z(5)[1]],
        }
    }

    /// The command for reference `r` and measurement `y` at this sample. Does not change the
    /// state, so calling it again with the same inputs gives the same output.
    pub fn output(&self, r: &Reference, y: &Measurement) -> Output {
        let y = &self.effective_measurement(y);
        let init;
        let ch: &[ChannelState; 6] = if self.started {
            &self.channels
        } else {
            init = self.initial_channels(r, y);
            &init
        };
        let p = &self.params;
        let mut o = Output::default();
        for (i, c) in ch.iter().enumerate() {
            o.eso[i] = c.eso.estimate(y.y(i), p.eso_method);
        }
        // Position channels → virtual forces.
        let mut u = [0.0; 3];
        for i in 0..3 {
            let (ui, s, e) = self.law(&ch[i], i, y, &o.eso[i]);
            u[i] = ui;
            o.s[i] = s;
            o.e[i] = e;
        }
        let g_ff = if p.gravity_ff { p.mass * p.g } else { 0.0 };
        u[2] += g_ff;
        o.virtual_force = u;
        let ul = limit_force(u, &p.limits);
        let psi_d = if p.invert_at_measured_yaw {
            y.att[2]
        } else {
            ch[5].td.value()
        };
        let (f, phi_d, theta_d) = invert(ul, psi_d);
        o.phi_d = phi_d;
        o.theta_d = theta_d;
        for i in 0..3 {
            o.target[i] = r.pos[i];
        }
        o.target[3] = phi_d;
        o.target[4] = theta_d;
        o.target[5] = r.psi;
        // Attitude channels → torques.
        let mut tau_cmd = [0.0; 3];
        for (i, c) in ch.iter().enumerate().skip(3) {
            let (ui, s, e) = self.law(c, i, y, &o.eso[i]);
            let lim = p.limits.torque_max[i - 3];
            tau_cmd[i - 3] = ui.clamp(-lim, lim);
            o.saturation[i] = -ui; // + what is delivered, below
            o.s[i] = s;
            o.e[i] = e;
        }
        let request = Vector4::new(f, tau_cmd[0], tau_cmd[1], tau_cmd[2]);
        // What the actuators deliver at this sample: the request (ideal actuators), or what
        // rotors inside their range give, from the estimated rotor speeds when they lag.
        let delivered = if p.allocation {
            let a = p.mixer.allocate(&request, p.omega_min, p.omega_max);
            o.omega = a.omega;
            o.thrust = a.delivered[0];
            o.tau = [a.delivered[1], a.delivered[2], a.delivered[3]];
            if p.motor_tau > 0.0 && self.started {
                p.mixer.forces(&Vector4::from(self.rotor.map(|w| w * w)))
            } else {
                a.delivered
            }
        } else {
            o.omega = p.mixer.speeds(&request, p.omega_max);
            o.thrust = f;
            o.tau = tau_cmd;
            request
        };
        let realised = thrust_force(delivered[0], y.att[0], y.att[1], y.att[2]);
        let shortfall = if f > 0.0 { delivered[0] / f } else { 1.0 };
        for i in 0..3 {
            o.applied[i] = realised[i];
            o.saturation[i] = ul[i] * shortfall - u[i];
            o.applied[3 + i] = delivered[1 + i];
            o.saturation[3 + i] += delivered[1 + i];
        }
        o.applied[2] -= g_ff;
        o
    }

    /// Move the states one step of length `h` on, given the sample's inputs and the output
    /// [`Controller::output`] computed from them.
    pub fn advance(&mut self, r: &Reference, y: &Measurement, o: &Output, h: f64) {
        if !self.started {
            self.channels = self.initial_channels(r, y);
            self.rotor = o.omega;
            self.started = true;
        }
        let raw = [y.pos[0], y.pos[1], y.pos[2], y.att[0], y.att[1], y.att[2]];
        let y = &self.effective_measurement(y);
        self.last_pose = raw;
        let p = &self.params;
        if p.allocation && p.motor_tau > 0.0 {
            // Exact first-order lag over the step, the command held: ϖ → ϖc + (ϖ − ϖc)e^(−h/τ).
            let decay = libm::exp(-h / p.motor_tau);
            for (w, c) in self.rotor.iter_mut().zip(o.omega) {
                *w = c + (*w - c) * decay;
            }
        }
        for (i, c) in self.channels.iter_mut().enumerate() {
            let cp = &p.channels[i];
            c.td.step(o.target[i], &cp.td, h);
            c.eso.step(y.y(i), o.applied[i], &cp.eso, p.eso_method, h);
            if p.kind == ControllerKind::PidPid {
                c.pid.step(o.e[i], o.saturation[i], &cp.pid, h);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn defaults_are_valid_and_paper_attitude_exponents_are_not() {
        let p = ControllerParams::default();
        assert!(p.validate().is_ok());
        let mut bad = p;
        bad.channels[Channel::Theta as usize].tsm.p = 7;
        bad.channels[Channel::Theta as usize].tsm.q = 3;
        let e = bad.validate().unwrap_err();
        assert_eq!(
            (e.prefix, e.name, e.rule),
            (Some("theta"), "p", Rule::PqBetweenOneAndTwo)
        );
    }

    #[test]
    fn euler_step_rule_names_the_channel() {
        let p = ControllerParams {
            eso_method: Discretisation::Euler,
            ..Default::default()
        };
        assert!(p.validate_step(1e-3).is_ok());
        let e = p.validate_step(0.05).unwrap_err(); // φ: 50·0.05 = 2.5 ≥ 2
        assert_eq!((e.prefix, e.rule), (Some("phi"), Rule::EulerStability));
    }

    proptest! {
        #[test]
        fn inversion_round_trips(phi in -1.2f64..1.2, theta in -1.2f64..1.2, psi in -3.1f64..3.1, f in 0.1f64..100.0) {
            let u = thrust_force(f, phi, theta, psi);
            let (f2, phi2, theta2) = invert(u, psi);
            prop_assert!((f2 - f).abs() < 1e-12 * f.max(1.0));
            prop_assert!((phi2 - phi).abs() < 1e-12);
            prop_assert!((theta2 - theta).abs() < 1e-12);
        }

        #[test]
        fn limited_force_respects_limits(ux in -100f64..100.0, uy in -100f64..100.0, uz in -100f64..100.0) {
            let l = ControllerParams::default().limits;
            let v = limit_force([ux, uy, uz], &l);
            let f = (v[0]*v[0] + v[1]*v[1] + v[2]*v[2]).sqrt();
            prop_assert!(f <= l.thrust_max * (1.0 + 1e-12) && f >= l.thrust_min);
            prop_assert!(v[0].hypot(v[1]) <= v[2] * l.tilt_max.tan() * (1.0 + 1e-12));
        }

        #[test]
        fn output_is_finite_for_finite_inputs(
            pos in proptest::array::uniform3(-50f64..50.0),
            att in proptest::array::uniform3(-3f64..3.0),
            vel in proptest::array::uniform3(-20f64..20.0),
            kind in 1i32..=4,
        ) {
            let p = ControllerParams { kind: ControllerKind::from_code(kind).unwrap(), ..Default::default() };
            let mut c = Controller::new(p);
            let r = Reference { pos: [1.0, 0.0, 2.0], psi: 1.0 };
            let y0 = Measurement::default();
            let o = c.output(&r, &y0);
            c.advance(&r, &y0, &o, 1e-3);
            let y = Measurement { pos, att, vel, rate: vel };
            let o = c.output(&r, &y);
            prop_assert!(o.thrust.is_finite() && o.tau.iter().all(|t| t.is_finite()));
            prop_assert!(o.omega.iter().all(|w| w.is_finite()));
            c.advance(&r, &y, &o, 1e-3);
            let o = c.output(&r, &y);
            prop_assert!(o.eso.iter().flatten().all(|v| v.is_finite()));
        }
    }

    #[test]
    fn output_does_not_change_state() {
        let mut c = Controller::default();
        let r = Reference {
            pos: [1.0, 0.0, 2.0],
            psi: 1.0,
        };
        let y = Measurement::default();
        let o1 = c.output(&r, &y);
        assert_eq!(o1, c.output(&r, &y));
        c.advance(&r, &y, &o1, 1e-3);
        let snapshot = c.clone();
        let _ = c.output(&r, &y);
        assert_eq!(snapshot, c);
    }

    #[test]
    fn exponents_changed_without_rebuild_still_take_effect() {
        // A user of quadcore who edits `params` and forgets `rebuild` gets the same command
        // as one who rebuilds: the stale powers are detected and built per sample.
        let r = Reference {
            pos: [0.3, -0.2, 1.0],
            psi: 0.4,
        };
        let y = Measurement {
            pos: [0.1, 0.05, 0.7],
            att: [0.02, -0.01, 0.1],
            vel: [0.2, -0.1, 0.3],
            rate: [0.05, 0.02, -0.03],
        };
        let mut stale = Controller {
            params: ControllerParams {
                td_start_at_measurement: false,
                ..Default::default()
            },
            ..Default::default()
        };
        for _ in 0..20 {
            let o = stale.output(&r, &y);
            stale.advance(&r, &y, &o, 1e-3);
        }
        let o0 = stale.output(&r, &y);
        let z = &mut stale.params.channels[Channel::Z as usize].tsm;
        (z.m, z.n, z.p, z.q) = (9, 5, 7, 5);
        let mut rebuilt = stale.clone();
        rebuilt.rebuild();
        let (o_stale, o_rebuilt) = (stale.output(&r, &y), rebuilt.output(&r, &y));
        assert_eq!(o_stale, o_rebuilt);
        assert_ne!(o_stale.s[2], o0.s[2], "the z exponents must change S_z");
    }

    #[test]
    fn hover_at_start_needs_only_gravity() {
        // At rest at the reference: e = ė = 0, D̂ = 0 → thrust = m·g, no torque, level.
        let c = Controller::default();
        let r = Reference::default();
        let o = c.output(&r, &Measurement::default());
        assert!((o.thrust - 2.0 * 9.81).abs() < 1e-12);
        assert_eq!(o.tau, [0.0; 3]);
        assert_eq!((o.phi_d, o.theta_d), (0.0, 0.0));
        let w = (2.0 * 9.81 / (4.0 * 8e-6f64)).sqrt();
        assert!(o.omega.iter().all(|v| (v - w).abs() < 1e-9));
    }
}

#[cfg(test)]
mod allocation_tests {
    use super::*;
    use crate::mixer::Mixer;

    /// A 0.68 kg vehicle with rotors in [0, 838] rad/s (thrust ≤ 24 N, roll torque ≤ 1.44 N·m).
    fn small() -> ControllerParams {
        let mut p = ControllerParams {
            mass: 0.68,
            allocation: true,
            omega_max: 838.0,
            mixer: Mixer {
                l: 0.17,
                c_t: 8.54858e-6,
                c_m: 1.36777e-7,
            },
            ..Default::default()
        };
        p.limits.thrust_max = 24.0;
        for c in &mut p.channels[3..] {
            c.eso.b0 = 140.0;
        }
        p
    }

    #[test]
    fn outputs_are_what_the_allocated_rotors_deliver_and_the_esos_see_it() {
        let mut c = Controller::new(small());
        // A far reference: the laws ask for more than the rotors can give.
        let r = Reference {
            pos: [5.0, -5.0, 10.0],
            psi: 2.0,
        };
        let y = Measurement::default();
        let mut o = c.output(&r, &y);
        for _ in 0..200 {
            c.advance(&r, &y, &o, 1e-3);
            o = c.output(&r, &y);
            assert!(
                o.omega.iter().all(|w| (0.0..=838.0).contains(w)),
                "{:?}",
                o.omega
            );
            let w2 = Vector4::from(o.omega.map(|w| w * w));
            let delivered = c.params.mixer.forces(&w2);
            let out = [o.thrust, o.tau[0], o.tau[1], o.tau[2]];
            for (a, b) in out.iter().zip(delivered.iter()) {
                assert!(
                    (a - b).abs() <= 1e-9 * b.abs().max(1.0),
                    "{out:?} vs {delivered:?}"
                );
            }
            // The attitude ESOs are fed the delivered torques (no motor lag here).
            assert_eq!([o.applied[3], o.applied[4], o.applied[5]], o.tau);
        }
        // Saturated: the yaw request (last priority) was cut.
        assert!(o.saturation[5] != 0.0);
    }

    #[test]
    fn with_motor_lag_the_rotor_estimate_follows_the_command_exactly() {
        let mut p = small();
        p.motor_tau = 0.02;
        let mut c = Controller::new(p);
        let r = Reference {
            pos: [0.0, 0.0, 1.0],
            psi: 0.0,
        };
        let y = Measurement::default();
        let o = c.output(&r, &y);
        c.advance(&r, &y, &o, 1e-3);
        let w0 = c.rotor;
        let o = c.output(&r, &y);
        c.advance(&r, &y, &o, 1e-3);
        // ϖ1 = ϖc + (ϖ0 − ϖc)·e^(−h/τ) with h/τ = 0.05.
        let k = (-0.05f64).exp();
        for ((w, w0), wc) in c.rotor.iter().zip(w0).zip(o.omega) {
            assert!((w - (wc + (w0 - wc) * k)).abs() < 1e-9);
        }
    }

    #[test]
    fn allocation_off_keeps_the_ideal_actuators() {
        let mut p = small();
        p.allocation = false;
        for ch in &mut p.channels[3..] {
            ch.eso.b0 = 0.8; // the paper's vehicle: large torques
        }
        let mut c = Controller::new(p);
        let r = Reference {
            pos: [5.0, -5.0, 10.0],
            psi: 2.0,
        };
        let y = Measurement::default();
        let mut peak: f64 = 0.0;
        for _ in 0..300 {
            let o = c.output(&r, &y);
            peak = o.tau.iter().fold(peak, |a, t| a.max(t.abs()));
            c.advance(&r, &y, &o, 1e-3);
        }
        // The laws' torques go out unclipped (beyond the 1.44 N·m the rotors could give).
        assert!(peak > 2.0, "{peak}");
    }
}

#[cfg(test)]
mod inversion_yaw_tests {
    use super::*;

    /// With `invert_at_measured_yaw`, `R(φd, θd, ψ measured)·e3·f` is the limited virtual force:
    /// the thrust points where the position laws asked even when ψ is off its reference.
    #[test]
    fn measured_yaw_inversion_points_the_thrust_where_asked() {
        let p = ControllerParams {
            invert_at_measured_yaw: true,
            ..Default::default()
        };
        let c = Controller::new(p);
        let r = Reference {
            pos: [0.0, 0.0, 0.0],
            psi: 1.0,
        };
        // Yawed 2 rad away from the reference, moving sideways: the x, y laws ask for force.
        let y = Measurement {
            att: [0.0, 0.0, -1.0],
            vel: [0.3, -0.2, 0.0],
            ..Default::default()
        };
        let mut c2 = c.clone();
        let o0 = c2.output(&r, &y);
        c2.advance(&r, &y, &o0, 1e-3);
        let y1 = Measurement {
            pos: [0.01, -0.02, 0.0],
            ..y
        };
        let o = c2.output(&r, &y1);
        let ul = limit_force(o.virtual_force, &c2.params.limits);
        let v = thrust_force(o.thrust, o.phi_d, o.theta_d, y1.att[2]);
        for i in 0..3 {
            assert!((v[i] - ul[i]).abs() < 1e-9 * ul[2], "{v:?} vs {ul:?}");
        }
        assert!(
            ul[0].hypot(ul[1]) > 1e-3,
            "the test needs a horizontal force: {ul:?}"
        );
    }
}
