//! `QuadrotorController`: the four-channel CGNFTSMC controller (and its baselines) as an FMI 2.0
//! co-simulation model (design §5–§6).
//!
//! Sampled data with direct feedthrough: after the inputs at `t` are set, the outputs are the
//! command for `[t, t+h)` computed from them ([`quadcore::Controller::output`]); `fmi2DoStep`
//! then advances the TD/ESO states ([`quadcore::Controller::advance`]). Outputs read after the
//! step, before new inputs are set, hold that command (zero-order hold).

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use super::model_error;
use crate::fmi::model::{
    Dependencies, Documentation, Model, ModelError, Names, Variability, Variable,
};
use fmi23_export::table::{Table, Variables};
use fmi23_export::{boolean, integer, real};
use quadcore::controller::{ControllerParams, Output, Reference};
use quadcore::eso::Discretisation;
use quadcore::{ControllerKind, Measurement};

/// The controller model: core controller (parameters + state), inputs and the last output.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Controller {
    core: quadcore::Controller,
    /// `controller` as set (validated at `apply_parameters`).
    kind: i32,
    /// `eso_method` as set.
    eso_method: i32,
    reference: Reference,
    meas: Measurement,
    /// What the outputs read: computed from the current inputs and parameters by
    /// `update_outputs` (the glue calls it when they changed), and after a step the command of
    /// that step, held.
    out: Output,
}

impl Default for Controller {
    fn default() -> Self {
        let core = quadcore::Controller::new(ControllerParams::default());
        let kind = core.params.kind.code();
        let eso_method = core.params.eso_method.code();
        let mut c = Self {
            core,
            kind,
            eso_method,
            reference: Reference::default(),
            meas: Measurement::default(),
            out: Output::default(),
        };
        c.refresh();
        c
    }
}

impl Controller {
    fn refresh(&mut self) {
        self.out = self.core.output(&self.reference, &self.meas);
    }
}

/// Declares an input stored at `m.$field` (setting it makes the glue recompute the outputs).
macro_rules! stale_input {
    ($t:ident, $name:literal, $unit:literal, $what:literal, $($field:tt)+) => {
        $t.input($name, $unit, $what, |m| m.$($field)+, |m, v| m.$($field)+ = v);
    };
}

/// Declares the parameters of channel `$i` named `$c`.
macro_rules! channel_parameters {
    ($t:ident, $i:literal, $c:literal, $u:literal) => {
        let tunable = Variability::Tunable;
        real!($t, concat!($c, ".alpha"), tunable, None, "NFTSMC alpha > 0: weight of sig(e, m/n) in the surface S"; core.params.channels[$i].tsm.alpha);
        real!($t, concat!($c, ".beta"), tunable, None, "NFTSMC beta > 0: weight of sig(de/dt, p/q) in the surface S"; core.params.channels[$i].tsm.beta);
        integer!($t, concat!($c, ".m"), tunable, "NFTSMC exponent numerator m (positive odd), m/n >= p/q"; core.params.channels[$i].tsm.m);
        integer!($t, concat!($c, ".n"), tunable, "NFTSMC exponent denominator n (positive odd)"; core.params.channels[$i].tsm.n);
        integer!($t, concat!($c, ".p"), tunable, "NFTSMC exponent numerator p (positive odd), 1 < p/q < 2"; core.params.channels[$i].tsm.p);
        integer!($t, concat!($c, ".q"), tunable, "NFTSMC exponent denominator q (positive odd)"; core.params.channels[$i].tsm.q);
        real!($t, concat!($c, ".k1"), tunable, None, "NFTSMC linear reaching gain k1 > 0"; core.params.channels[$i].tsm.k1);
        real!($t, concat!($c, ".k2"), tunable, None, "NFTSMC switching gain k2 > 0 (through sat(S, delta))"; core.params.channels[$i].tsm.k2);
        real!($t, concat!($c, ".delta"), tunable, None, "boundary-layer thickness delta > 0 of sat(S, delta)"; core.params.channels[$i].tsm.delta);
        real!($t, concat!($c, ".omega_o"), tunable, Some("rad/s"), "ESO bandwidth omega_o > 0 (all observer poles at -omega_o)"; core.params.channels[$i].eso.omega_o);
        real!($t, concat!($c, ".b0"), tunable, None, "nominal input gain b0 > 0 (1/m or 1/I) of the ESO and the laws"; core.params.channels[$i].eso.b0);
        real!($t, concat!($c, ".td.r1"), tunable, Some(concat!($u, "/s2")), "TD speed factor r1 > 0 (bound on the smoothed reference's acceleration)"; core.params.channels[$i].td.r1);
        real!($t, concat!($c, ".td.r2"), tunable, Some(concat!($u, "/s3")), "second TD speed factor r2 > 0 (bound on its jerk)"; core.params.channels[$i].td.r2);
        real!($t, concat!($c, ".td.h0"), tunable, Some("s"), "TD filter factor h0 > 0 (max(h0, h) is used)"; core.params.channels[$i].td.h0);
        real!($t, concat!($c, ".omega_c"), tunable, Some("rad/s"), "PD+ESO controller bandwidth omega_c > 0 (kp = omega_c^2, kd = 2 omega_c)"; core.params.channels[$i].omega_c);
        real!($t, concat!($c, ".pid.kp"), tunable, Some("1/s2"), "PID-PID proportional gain kp >= 0 (acceleration units)"; core.params.channels[$i].pid.kp);
        real!($t, concat!($c, ".pid.ki"), tunable, Some("1/s3"), "PID-PID integral gain ki >= 0"; core.params.channels[$i].pid.ki);
        real!($t, concat!($c, ".pid.kd"), tunable, Some("1/s"), "PID-PID derivative gain kd >= 0 (on the measured rate)"; core.params.channels[$i].pid.kd);
        real!($t, concat!($c, ".pid.i_limit"), tunable, Some(concat!($u, "/s2")), "PID-PID anti-windup clamp on ki*integral(e) > 0"; core.params.channels[$i].pid.i_limit);
    };
}

/// The measured pose: every output depends on all of it at a communication point, since a pose
/// repeated bit for bit switches every channel to its ESO's prediction
/// ([`quadcore::Controller::effective_measurement`]).
const POSE: &[&str] = &["x", "y", "z", "phi", "theta", "psi"];
const REFERENCE: &[&str] = &["x_ref", "y_ref", "z_ref", "psi_ref"];
const RATES: &[&str] = &["vx", "vy", "vz", "phi_dot", "theta_dot", "psi_dot"];
/// The gravity feed-forward added to `u_z`.
const GRAVITY_FF: &[&str] = &["gravity_ff", "mass", "g"];
/// The limits of the virtual force.
const FORCE_LIMITS: &[&str] = &["limits.thrust_min", "limits.thrust_max", "limits.tilt_max"];
/// The yaw the inversion uses: measured, or the yaw TD's (which starts at the measurement or at
/// the reference).
const INVERSION_YAW: &[&str] = &[
    "invert_at_measured_yaw",
    "td_start_at_measurement",
    "psi",
    "psi_ref",
];
/// The allocation: with it, rotors inside `[omega_min, omega_max]` deliver the roll and pitch
/// torques first (scaled together if they do not fit), then the thrust, then the yaw torque
/// (`C_M`) with what is left.
const ALLOCATION: &[&str] = &["allocation", "l", "C_T", "omega_min", "omega_max"];
/// The yaw row of the mixer.
const YAW_MIXER: &[&str] = &["C_M"];

// What a channel's law depends on at the first sample, in Initialization Mode (FMI 2.0
// section 2.2.8, `<InitialUnknowns>`). Every TD starts at rest at the measurement (or, with
// `td_start_at_measurement` false, x, y, z and psi at the reference), every ESO at rest at the
// measurement with no correction yet: so `e = 0` or `reference - measurement`, the smoothed
// reference's rate and acceleration and the ESO's rate and disturbance are 0, and
// `de/dt = 0` (ESO laws) or `-measured rate` (NFTSMC, PID-PID). The TD speeds, `omega_o`,
// `eso_method`, `pid.ki`, `pid.i_limit` and `motor_tau` act from the first step on.

/// The law of channel `$c` tracking input `$r`, measured by `$y` and `$yd`: all of the law.
macro_rules! tracked_law {
    ($c:literal, $r:literal, $y:literal, $yd:literal) => {
        &[
            "controller",
            "td_start_at_measurement",
            $r,
            $y,
            $yd,
            concat!($c, ".alpha"),
            concat!($c, ".beta"),
            concat!($c, ".m"),
            concat!($c, ".n"),
            concat!($c, ".p"),
            concat!($c, ".q"),
            concat!($c, ".k1"),
            concat!($c, ".k2"),
            concat!($c, ".delta"),
            concat!($c, ".b0"),
            concat!($c, ".omega_c"),
            concat!($c, ".pid.kp"),
            concat!($c, ".pid.kd"),
        ]
    };
}

/// The surface `S` of channel `$c` as [`tracked_law`].
macro_rules! tracked_surface {
    ($c:literal, $r:literal, $y:literal, $yd:literal) => {
        &[
            "controller",
            "td_start_at_measurement",
            $r,
            $y,
            $yd,
            concat!($c, ".alpha"),
            concat!($c, ".beta"),
            concat!($c, ".m"),
            concat!($c, ".n"),
            concat!($c, ".p"),
            concat!($c, ".q"),
        ]
    };
}

/// The law of roll or pitch channel `$c` with rate input `$yd`: its TD starts at the
/// measurement whatever `td_start_at_measurement` says (the desired angle is not known before
/// the first sample), so `e = 0` and only the rate terms are left; `$limit` clamps it.
macro_rules! attitude_law {
    ($c:literal, $yd:literal, $limit:literal) => {
        &[
            "controller",
            $yd,
            $limit,
            concat!($c, ".beta"),
            concat!($c, ".p"),
            concat!($c, ".q"),
            concat!($c, ".k1"),
            concat!($c, ".k2"),
            concat!($c, ".delta"),
            concat!($c, ".b0"),
            concat!($c, ".pid.kd"),
        ]
    };
}

/// The surface `S` of roll or pitch channel `$c`, as [`attitude_law`].
macro_rules! attitude_surface {
    ($c:literal, $yd:literal) => {
        &[
            "controller",
            $yd,
            concat!($c, ".beta"),
            concat!($c, ".p"),
            concat!($c, ".q"),
        ]
    };
}

const X_LAW: &[&str] = tracked_law!("x", "x_ref", "x", "vx");
const Y_LAW: &[&str] = tracked_law!("y", "y_ref", "y", "vy");
const Z_LAW: &[&str] = tracked_law!("z", "z_ref", "z", "vz");
const PSI_LAW: &[&str] = tracked_law!("psi", "psi_ref", "psi", "psi_dot");
const PHI_LAW: &[&str] = attitude_law!("phi", "phi_dot", "limits.torque_max_x");
const THETA_LAW: &[&str] = attitude_law!("theta", "theta_dot", "limits.torque_max_y");
const PSI_LIMIT: &[&str] = &["limits.torque_max_z"];

/// The measured roll and pitch rates (read by NFTSMC and PID-PID).
const ROLL_PITCH_RATES: &[&str] = &["phi_dot", "theta_dot"];
/// The inputs besides the pose that the thrust request (the limited virtual force's norm)
/// depends on: the position references (when the TDs start there) and measured velocities.
const THRUST_REQUEST: &[&str] = &["x_ref", "y_ref", "z_ref", "vx", "vy", "vz"];

/// The thrust: the request, and with the allocation what the roll and pitch torques leave of
/// the rotors' range (the delivered thrust is `C_T` times the sum of the squared speeds, to
/// which the yaw torque adds nothing).
const THRUST: Dependencies = Dependencies {
    step: &[POSE, THRUST_REQUEST, ROLL_PITCH_RATES],
    init: &[
        X_LAW,
        Y_LAW,
        Z_LAW,
        GRAVITY_FF,
        FORCE_LIMITS,
        PHI_LAW,
        THETA_LAW,
        ALLOCATION,
    ],
};

/// The roll and pitch torques: their own laws, and with the allocation each other (scaled
/// together when they do not fit the rotors' range; thrust and yaw come after them).
const ROLL_PITCH: Dependencies = Dependencies {
    step: &[POSE, ROLL_PITCH_RATES],
    init: &[PHI_LAW, THETA_LAW, ALLOCATION],
};

/// The yaw torque and the rotor speeds: with the allocation, the yaw torque is what the rotors
/// have left after roll, pitch and thrust, so they depend on the whole request.
const COMMAND: Dependencies = Dependencies {
    step: &[POSE, REFERENCE, RATES],
    init: &[
        X_LAW,
        Y_LAW,
        Z_LAW,
        GRAVITY_FF,
        FORCE_LIMITS,
        PHI_LAW,
        THETA_LAW,
        PSI_LAW,
        PSI_LIMIT,
        ALLOCATION,
        YAW_MIXER,
    ],
};

/// `phi_d`, `theta_d`: the inversion of the limited virtual force at the inversion yaw.
const DESIRED_ATTITUDE: Dependencies = Dependencies {
    step: &[
        POSE,
        &["x_ref", "y_ref", "z_ref", "psi_ref", "vx", "vy", "vz"],
    ],
    init: &[X_LAW, Y_LAW, Z_LAW, GRAVITY_FF, FORCE_LIMITS, INVERSION_YAW],
};

/// Declares the ESO and sliding-variable outputs of channel `$i` named `$c`, measured by `$y`
/// and `$yd`; `$surface_step` and `$surface_init` are the surface's dependencies.
macro_rules! channel_outputs {
    ($t:ident, $i:literal, $c:literal, $u:literal, $y:literal, $surface_step:expr, $surface_init:expr) => {
        let estimate = |init: Names| Dependencies {
            step: &[POSE],
            init,
        };
        $t.output(
            concat!("eso.", $c, ".pos"),
            Some($u),
            "ESO estimate z1 of the channel's position/angle",
            estimate(&[&[$y]]),
            |m| m.out.eso[$i][0],
        );
        $t.output(
            concat!("eso.", $c, ".vel"),
            Some(concat!($u, "/s")),
            "ESO estimate z2 of the channel's rate",
            estimate(&[]),
            |m| m.out.eso[$i][1],
        );
        $t.output(
            concat!("eso.", $c, ".dist"),
            Some(concat!($u, "/s2")),
            "ESO estimate z3 of the channel's lumped disturbance",
            estimate(&[]),
            |m| m.out.eso[$i][2],
        );
        $t.output(
            concat!("s.", $c),
            None,
            "sliding variable S of the channel",
            Dependencies {
                step: &[POSE, $surface_step],
                init: &[$surface_init],
            },
            |m| m.out.s[$i],
        );
    };
}

#[rustfmt::skip]
fn table() -> Variables<Controller> {
    let mut t = Table::<Controller>::default();
    // Inputs: reference, measured pose, measured rates.
    stale_input!(t, "x_ref", "m", "reference x", reference.pos[0]);
    stale_input!(t, "y_ref", "m", "reference y", reference.pos[1]);
    stale_input!(t, "z_ref", "m", "reference z (up)", reference.pos[2]);
    stale_input!(t, "psi_ref", "rad", "reference yaw (not wrapped)", reference.psi);
    stale_input!(t, "x", "m", "measured x", meas.pos[0]);
    stale_input!(t, "y", "m", "measured y", meas.pos[1]);
    stale_input!(t, "z", "m", "measured z (up)", meas.pos[2]);
    stale_input!(t, "phi", "rad", "measured roll phi (ZYX Euler angle)", meas.att[0]);
    stale_input!(t, "theta", "rad", "measured pitch theta (ZYX Euler angle)", meas.att[1]);
    stale_input!(t, "psi", "rad", "measured yaw psi (ZYX Euler angle, not wrapped)", meas.att[2]);
    stale_input!(t, "vx", "m/s", "measured velocity dx/dt, world frame (PID-PID and NFTSMC only)", meas.vel[0]);
    stale_input!(t, "vy", "m/s", "measured velocity dy/dt, world frame (PID-PID and NFTSMC only)", meas.vel[1]);
    stale_input!(t, "vz", "m/s", "measured velocity dz/dt, world frame (PID-PID and NFTSMC only)", meas.vel[2]);
    stale_input!(t, "phi_dot", "rad/s", "measured Euler-angle rate dphi/dt, not the body rate p (PID-PID and NFTSMC only)", meas.rate[0]);
    stale_input!(t, "theta_dot", "rad/s", "measured Euler-angle rate dtheta/dt, not the body rate q (PID-PID and NFTSMC only)", meas.rate[1]);
    stale_input!(t, "psi_dot", "rad/s", "measured Euler-angle rate dpsi/dt, not the body rate r (PID-PID and NFTSMC only)", meas.rate[2]);
    // Outputs: the command for [t, t+h) and what produced it.
    let cmd = COMMAND;
    let att = DESIRED_ATTITUDE;
    t.output("thrust", Some("N"), "total thrust f", THRUST, |m| m.out.thrust);
    t.output("tau_x", Some("N.m"), "roll torque", ROLL_PITCH, |m| m.out.tau[0]);
    t.output("tau_y", Some("N.m"), "pitch torque", ROLL_PITCH, |m| m.out.tau[1]);
    t.output("tau_z", Some("N.m"), "yaw torque", cmd, |m| m.out.tau[2]);
    t.output("omega_1", Some("rad/s"), "rotor 1 (front right) speed from the mixer", cmd, |m| m.out.omega[0]);
    t.output("omega_2", Some("rad/s"), "rotor 2 (rear right) speed from the mixer", cmd, |m| m.out.omega[1]);
    t.output("omega_3", Some("rad/s"), "rotor 3 (rear left) speed from the mixer", cmd, |m| m.out.omega[2]);
    t.output("omega_4", Some("rad/s"), "rotor 4 (front left) speed from the mixer", cmd, |m| m.out.omega[3]);
    t.output("phi_d", Some("rad"), "desired roll from the exact inversion", att, |m| m.out.phi_d);
    t.output("theta_d", Some("rad"), "desired pitch from the exact inversion", att, |m| m.out.theta_d);
    let ux = Dependencies { step: &[POSE, &["x_ref", "vx"]], init: &[X_LAW] };
    let uy = Dependencies { step: &[POSE, &["y_ref", "vy"]], init: &[Y_LAW] };
    let uz = Dependencies { step: &[POSE, &["z_ref", "vz"]], init: &[Z_LAW, GRAVITY_FF] };
    t.output("u_x", Some("N"), "commanded virtual force x (before limits)", ux, |m| m.out.virtual_force[0]);
    t.output("u_y", Some("N"), "commanded virtual force y (before limits)", uy, |m| m.out.virtual_force[1]);
    t.output("u_z", Some("N"), "commanded virtual force z (before limits)", uz, |m| m.out.virtual_force[2]);
    channel_outputs!(t, 0, "x", "m", "x", &["x_ref", "vx"], tracked_surface!("x", "x_ref", "x", "vx"));
    channel_outputs!(t, 1, "y", "m", "y", &["y_ref", "vy"], tracked_surface!("y", "y_ref", "y", "vy"));
    channel_outputs!(t, 2, "z", "m", "z", &["z_ref", "vz"], tracked_surface!("z", "z_ref", "z", "vz"));
    channel_outputs!(t, 3, "phi", "rad", "phi", &["phi_dot"], attitude_surface!("phi", "phi_dot"));
    channel_outputs!(t, 4, "theta", "rad", "theta", &["theta_dot"], attitude_surface!("theta", "theta_dot"));
    channel_outputs!(t, 5, "psi", "rad", "psi", &["psi_ref", "psi_dot"], tracked_surface!("psi", "psi_ref", "psi", "psi_dot"));
    // Structural parameters.
    let fixed = Variability::Fixed;
    let tunable = Variability::Tunable;
    integer!(t, "controller", fixed, "control law: 1 CGNFTSMC (TD+ESO+NFTSMC), 2 NFTSMC without ESO, 3 PD+ESO, 4 PID-PID"; kind);
    integer!(t, "eso_method", fixed, "ESO discretisation: 1 ZOH current observer (stable for any step), 2 forward Euler (needs omega_o*h < 2)"; eso_method);
    boolean!(t, "gravity_ff", fixed, "feed m*g forward in u_z (the z ESO then estimates the disturbance without gravity)"; core.params.gravity_ff);
    boolean!(t, "invert_at_measured_yaw", fixed, "invert the virtual force at the measured yaw (true) or at the yaw TD's reference (false, design §3)"; core.params.invert_at_measured_yaw);
    boolean!(t, "td_start_at_measurement", fixed, "start every TD at the first measurement (true) or at the first reference (false)"; core.params.td_start_at_measurement);
    real!(t, "mass", tunable, Some("kg"), "nominal mass for the gravity feed-forward"; core.params.mass);
    real!(t, "g", tunable, Some("m/s2"), "gravity for the feed-forward"; core.params.g);
    real!(t, "limits.thrust_min", tunable, Some("N"), "lowest thrust command (> 0)"; core.params.limits.thrust_min);
    real!(t, "limits.thrust_max", tunable, Some("N"), "highest thrust command"; core.params.limits.thrust_max);
    real!(t, "limits.tilt_max", tunable, Some("rad"), "largest commanded tilt of the thrust vector, in (0, pi/2)"; core.params.limits.tilt_max);
    real!(t, "limits.torque_max_x", tunable, Some("N.m"), "roll torque limit"; core.params.limits.torque_max[0]);
    real!(t, "limits.torque_max_y", tunable, Some("N.m"), "pitch torque limit"; core.params.limits.torque_max[1]);
    real!(t, "limits.torque_max_z", tunable, Some("N.m"), "yaw torque limit"; core.params.limits.torque_max[2]);
    real!(t, "l", tunable, Some("m"), "arm length of the mixer"; core.params.mixer.l);
    real!(t, "C_T", tunable, Some("N.s2"), "rotor thrust coefficient of the mixer"; core.params.mixer.c_t);
    real!(t, "C_M", tunable, Some("N.m.s2"), "rotor drag-torque coefficient of the mixer"; core.params.mixer.c_m);
    real!(t, "omega_max", tunable, Some("rad/s"), "rotor speed limit of the mixer outputs"; core.params.omega_max);
    real!(t, "omega_min", tunable, Some("rad/s"), "lowest rotor speed, used by the allocation"; core.params.omega_min);
    boolean!(t, "allocation", fixed, "saturation-aware allocation: thrust and torques become what rotors in [omega_min, omega_max] deliver (roll/pitch first, then thrust, yaw last), and the ESOs see that; off: ideal actuators (the paper)"; core.params.allocation);
    real!(t, "motor_tau", tunable, Some("s"), "motor time constant the allocation assumes (0: none); the ESOs then see what the estimated rotor speeds deliver"; core.params.motor_tau);
    channel_parameters!(t, 0, "x", "m");
    channel_parameters!(t, 1, "y", "m");
    channel_parameters!(t, 2, "z", "m");
    channel_parameters!(t, 3, "phi", "rad");
    channel_parameters!(t, 4, "theta", "rad");
    channel_parameters!(t, 5, "psi", "rad");
    t.finish()
}

impl Model for Controller {
    const PROVENANCE: fmi23_export::model::Provenance = fmi23_export::provenance!();
    const MODEL_IDENTIFIER: &'static str = "QuadrotorController";
    const GUID: &'static str = "{8c4e1d2a-6b3f-4a5e-9c7d-1f2e3a4b5c6d}";
    const DESCRIPTION: &'static str = "Composite global non-singular fast terminal sliding-mode \
        quadrotor controller (TD + ESO + NFTSMC per channel) with PID-PID, NFTSMC and PD+ESO \
        baselines";
    const DOCUMENTATION: Documentation = super::doc::CONTROLLER;

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Variables<Controller>> = OnceLock::new();
        TABLE.get_or_init(table).as_slice()
    }

    fn apply_parameters(&mut self) -> Result<(), ModelError> {
        let p = &mut self.core.params;
        p.kind = ControllerKind::from_code(self.kind).ok_or_else(|| ModelError {
            variable: Some("controller"),
            message: format!(
                "value {} is not 1 (CGNFTSMC), 2 (NFTSMC), 3 (PD+ESO) or 4 (PID-PID)",
                self.kind
            ),
        })?;
        p.eso_method = Discretisation::from_code(self.eso_method).ok_or_else(|| ModelError {
            variable: Some("eso_method"),
            message: format!("value {} is not 1 (ZOH) or 2 (Euler)", self.eso_method),
        })?;
        p.validate().map_err(model_error)?;
        self.core.rebuild();
        Ok(())
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        self.refresh();
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        self.core.params.validate_step(h).map_err(model_error)?;
        // `out` is this sample's command (the glue refreshed it if an input changed).
        self.core.advance(&self.reference, &self.meas, &self.out, h);
        // Zero-order hold: until an input or a parameter is set, the outputs keep the command
        // of the step just taken. A master that reads outputs right after each step (a Jacobi
        // master, fmucontainer's sequential mode) so gets the command computed from the inputs
        // it last set; one that sets the new inputs first gets the new sample (design §6).
        Ok(())
    }
}
