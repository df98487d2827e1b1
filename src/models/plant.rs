//! `QuadrotorPlant`: the paper's Newton–Euler quadrotor (z up, design §2) as an FMI 2.0
//! co-simulation model. No direct feedthrough: its outputs are its state at the communication
//! point; `fmi2DoStep` integrates with RK4 over fixed sub-steps, inputs held.

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use super::model_error;
use crate::fmi::model::{
    ContinuousState, Dependencies, Documentation, Model, ModelError, Variability, Variable,
};
use fmi23_export::table::{Table, Variables};
use fmi23_export::{input, integer, real};
use quadcore::plant::PlantInput;
use quadcore::InputMode;

/// The plant model.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Plant {
    core: quadcore::Plant,
    /// `input_mode` as set (validated at `apply_parameters`).
    input_mode: i32,
    /// False until the first step: until then (re)applying parameters resets the state to the
    /// initial-state parameters.
    started: bool,
}

impl Default for Plant {
    fn default() -> Self {
        let mut core = quadcore::Plant::default();
        // The inputs' start values: hover for the default vehicle (thrust m*g, rotors at hover
        // speed), so the FMU simulated alone with its start values hovers. Start values are
        // constants of the XML: they do not follow a changed `m`, `g` or `C_T`.
        core.input = PlantInput::hover(&core.params);
        let input_mode = core.params.input_mode.code();
        Self {
            core,
            input_mode,
            started: false,
        }
    }
}

/// Declares the output and initial-state parameter of state component `$i`. The output is the
/// state: no input reaches it at a communication point, and in Initialization Mode it is its
/// `init.<name>` parameter.
macro_rules! state_variable {
    ($t:ident, $i:literal, $name:literal, $unit:literal, $what:literal) => {
        $t.output(
            $name,
            Some($unit),
            $what,
            Dependencies {
                step: &[],
                init: &[&[concat!("init.", $name)]],
            },
            |m| m.core.state[$i],
        );
    };
    (init $t:ident, $i:literal, $init:literal, $unit:literal, $what:literal) => {
        real!($t, $init, Variability::Fixed, Some($unit), concat!("initial ", $what);
            core.params.initial[$i]);
    };
}

#[rustfmt::skip]
fn table() -> Variables<Plant> {
    let mut t = Table::<Plant>::default();
    input!(t, "thrust", "N", "total thrust f (input_mode 1; starts at m*g of the default vehicle)"; core.input.force_torque[0]);
    input!(t, "tau_x", "N.m", "roll torque (input_mode 1)"; core.input.force_torque[1]);
    input!(t, "tau_y", "N.m", "pitch torque (input_mode 1)"; core.input.force_torque[2]);
    input!(t, "tau_z", "N.m", "yaw torque (input_mode 1)"; core.input.force_torque[3]);
    input!(t, "omega_1", "rad/s", "rotor 1 (front right) speed command (input_mode 2; the four start at the hover speed of the default vehicle)"; core.input.omega[0]);
    input!(t, "omega_2", "rad/s", "rotor 2 (rear right) speed command (input_mode 2)"; core.input.omega[1]);
    input!(t, "omega_3", "rad/s", "rotor 3 (rear left) speed command (input_mode 2)"; core.input.omega[2]);
    input!(t, "omega_4", "rad/s", "rotor 4 (front left) speed command (input_mode 2)"; core.input.omega[3]);
    input!(t, "d_x", "m/s2", "disturbance acceleration d1 on x"; core.input.disturbance[0]);
    input!(t, "d_y", "m/s2", "disturbance acceleration d2 on y"; core.input.disturbance[1]);
    input!(t, "d_z", "m/s2", "disturbance acceleration d3 on z"; core.input.disturbance[2]);
    input!(t, "d_phi", "rad/s2", "disturbance acceleration d4 on roll"; core.input.disturbance[3]);
    input!(t, "d_theta", "rad/s2", "disturbance acceleration d5 on pitch"; core.input.disturbance[4]);
    input!(t, "d_psi", "rad/s2", "disturbance acceleration d6 on yaw"; core.input.disturbance[5]);
    state_variable!(t, 0, "x", "m", "position x");
    state_variable!(t, 1, "y", "m", "position y");
    state_variable!(t, 2, "z", "m", "position z (up)");
    state_variable!(t, 3, "phi", "rad", "roll phi (ZYX Euler angle)");
    state_variable!(t, 4, "theta", "rad", "pitch theta (ZYX Euler angle)");
    state_variable!(t, 5, "psi", "rad", "yaw psi (ZYX Euler angle, not wrapped)");
    state_variable!(t, 6, "vx", "m/s", "velocity dx/dt (world frame)");
    state_variable!(t, 7, "vy", "m/s", "velocity dy/dt (world frame)");
    state_variable!(t, 8, "vz", "m/s", "velocity dz/dt (world frame, up)");
    state_variable!(t, 9, "phi_dot", "rad/s", "Euler-angle rate dphi/dt (not the body rate p)");
    state_variable!(t, 10, "theta_dot", "rad/s", "Euler-angle rate dtheta/dt (not the body rate q)");
    state_variable!(t, 11, "psi_dot", "rad/s", "Euler-angle rate dpsi/dt (not the body rate r)");
    // The rotors start at the hover speed of the vehicle as set.
    let rotor = Dependencies { step: &[], init: &[&["m", "g", "C_T", "omega_min", "omega_max"]] };
    t.output("rotor_1", Some("rad/s"), "rotor 1 actual speed (input_mode 2 with motor lag; starts at the hover speed)", rotor, |m| m.core.state[12]);
    t.output("rotor_2", Some("rad/s"), "rotor 2 actual speed", rotor, |m| m.core.state[13]);
    t.output("rotor_3", Some("rad/s"), "rotor 3 actual speed", rotor, |m| m.core.state[14]);
    t.output("rotor_4", Some("rad/s"), "rotor 4 actual speed", rotor, |m| m.core.state[15]);
    let tunable = Variability::Tunable;
    let fixed = Variability::Fixed;
    real!(t, "m", tunable, Some("kg"), "mass"; core.params.m);
    real!(t, "g", tunable, Some("m/s2"), "gravitational acceleration"; core.params.g);
    real!(t, "Ix", tunable, Some("kg.m2"), "moment of inertia about x"; core.params.inertia[0]);
    real!(t, "Iy", tunable, Some("kg.m2"), "moment of inertia about y"; core.params.inertia[1]);
    real!(t, "Iz", tunable, Some("kg.m2"), "moment of inertia about z"; core.params.inertia[2]);
    real!(t, "l", tunable, Some("m"), "arm length (rotor-speed mode mixer)"; core.params.mixer.l);
    real!(t, "k1", tunable, Some("N.s/m"), "translational drag on x"; core.params.drag[0]);
    real!(t, "k2", tunable, Some("N.s/m"), "translational drag on y"; core.params.drag[1]);
    real!(t, "k3", tunable, Some("N.s/m"), "translational drag on z"; core.params.drag[2]);
    real!(t, "k4", tunable, Some("N.m.s"), "rotational drag on roll"; core.params.drag[3]);
    real!(t, "k5", tunable, Some("N.m.s"), "rotational drag on pitch"; core.params.drag[4]);
    real!(t, "k6", tunable, Some("N.m.s"), "rotational drag on yaw"; core.params.drag[5]);
    real!(t, "C_T", tunable, Some("N.s2"), "rotor thrust coefficient (not in the paper)"; core.params.mixer.c_t);
    real!(t, "C_M", tunable, Some("N.m.s2"), "rotor drag-torque coefficient (not in the paper)"; core.params.mixer.c_m);
    integer!(t, "input_mode", fixed, "1 thrust and torques (the paper's simulation), 2 rotor speeds through the X mixer"; input_mode);
    real!(t, "omega_min", tunable, Some("rad/s"), "lowest rotor speed"; core.params.omega_min);
    real!(t, "omega_max", tunable, Some("rad/s"), "highest rotor speed"; core.params.omega_max);
    real!(t, "motor_tau", tunable, Some("s"), "first-order motor time constant (0: no lag)"; core.params.motor_tau);
    real!(t, "max_substep", tunable, Some("s"), "largest RK4 sub-step; a step h uses ceil(h/max_substep) equal sub-steps"; core.params.max_substep);
    state_variable!(init t, 0, "init.x", "m", "position x");
    state_variable!(init t, 1, "init.y", "m", "position y");
    state_variable!(init t, 2, "init.z", "m", "position z (up)");
    state_variable!(init t, 3, "init.phi", "rad", "roll");
    state_variable!(init t, 4, "init.theta", "rad", "pitch");
    state_variable!(init t, 5, "init.psi", "rad", "yaw");
    state_variable!(init t, 6, "init.vx", "m/s", "velocity dx/dt (world frame)");
    state_variable!(init t, 7, "init.vy", "m/s", "velocity dy/dt (world frame)");
    state_variable!(init t, 8, "init.vz", "m/s", "velocity dz/dt (world frame, up)");
    state_variable!(init t, 9, "init.phi_dot", "rad/s", "Euler-angle rate dphi/dt");
    state_variable!(init t, 10, "init.theta_dot", "rad/s", "Euler-angle rate dtheta/dt");
    state_variable!(init t, 11, "init.psi_dot", "rad/s", "Euler-angle rate dpsi/dt");
    integer!(t, "max_substeps", tunable, "most RK4 sub-steps one fmi2DoStep may take, 1 to 250000: a step needing more (h > max_substeps*max_substep) is refused with fmi2Error, so every call returns in bounded time"; core.params.max_substeps);
    derivatives(&mut t);
    t.finish()
}

// Model Exchange: the derivatives of the 16 states, read by `fmi2GetDerivatives` (and, one at a
// time, by `fmi2GetReal`). What each depends on, among the inputs and states (`<Derivatives>`)
// and among the inputs and parameters in Initialization Mode (a superset there: every parameter
// the equation or the initial rotor speed reads).
/// The rotor commands and speeds, one of which sets thrust and torques (the input mode and the
/// motor lag choose which).
const ROTORS: &[&str] = &[
    "omega_1", "omega_2", "omega_3", "omega_4", "rotor_1", "rotor_2", "rotor_3", "rotor_4",
];
/// What the thrust and the initial rotor speeds read in Initialization Mode.
const THRUST_INIT: &[&str] = &[
    "thrust",
    "omega_1",
    "omega_2",
    "omega_3",
    "omega_4",
    "m",
    "g",
    "C_T",
    "input_mode",
    "omega_min",
    "omega_max",
    "motor_tau",
];
/// What the torques read in Initialization Mode besides [`THRUST_INIT`].
const TORQUE_INIT: &[&str] = &["Ix", "Iy", "Iz", "l", "C_M"];

/// The derivative of state `$i`, named `der(<state>)`.
macro_rules! derivative {
    ($t:ident, $i:literal, $name:literal, $unit:literal, $step:expr, $init:expr) => {
        $t.derivative(
            concat!("der(", $name, ")"),
            Some($unit),
            concat!("time derivative of ", $name, " (Model Exchange)"),
            Dependencies {
                step: $step,
                init: $init,
            },
            |m| m.core.derivative(&m.core.state)[$i],
        );
    };
}

#[rustfmt::skip]
fn derivatives(t: &mut Table<Plant>) {
    derivative!(t, 0, "x", "m/s", &[&["vx"]], &[&["init.vx"]]);
    derivative!(t, 1, "y", "m/s", &[&["vy"]], &[&["init.vy"]]);
    derivative!(t, 2, "z", "m/s", &[&["vz"]], &[&["init.vz"]]);
    derivative!(t, 3, "phi", "rad/s", &[&["phi_dot"]], &[&["init.phi_dot"]]);
    derivative!(t, 4, "theta", "rad/s", &[&["theta_dot"]], &[&["init.theta_dot"]]);
    derivative!(t, 5, "psi", "rad/s", &[&["psi_dot"]], &[&["init.psi_dot"]]);
    derivative!(t, 6, "vx", "m/s2", &[&["phi", "theta", "psi", "vx", "thrust", "d_x"], ROTORS],
        &[&["init.phi", "init.theta", "init.psi", "init.vx", "k1", "d_x"], THRUST_INIT]);
    derivative!(t, 7, "vy", "m/s2", &[&["phi", "theta", "psi", "vy", "thrust", "d_y"], ROTORS],
        &[&["init.phi", "init.theta", "init.psi", "init.vy", "k2", "d_y"], THRUST_INIT]);
    derivative!(t, 8, "vz", "m/s2", &[&["phi", "theta", "vz", "thrust", "d_z"], ROTORS],
        &[&["init.phi", "init.theta", "init.vz", "k3", "d_z"], THRUST_INIT]);
    derivative!(t, 9, "phi_dot", "rad/s2", &[&["phi_dot", "theta_dot", "psi_dot", "tau_x", "d_phi"], ROTORS],
        &[&["init.phi_dot", "init.theta_dot", "init.psi_dot", "k4", "tau_x", "d_phi"], THRUST_INIT, TORQUE_INIT]);
    derivative!(t, 10, "theta_dot", "rad/s2", &[&["phi_dot", "theta_dot", "psi_dot", "tau_y", "d_theta"], ROTORS],
        &[&["init.phi_dot", "init.theta_dot", "init.psi_dot", "k5", "tau_y", "d_theta"], THRUST_INIT, TORQUE_INIT]);
    derivative!(t, 11, "psi_dot", "rad/s2", &[&["phi_dot", "theta_dot", "psi_dot", "tau_z", "d_psi"], ROTORS],
        &[&["init.phi_dot", "init.theta_dot", "init.psi_dot", "k6", "tau_z", "d_psi"], THRUST_INIT, TORQUE_INIT]);
    derivative!(t, 12, "rotor_1", "rad/s2", &[&["omega_1", "rotor_1"]], &[&["omega_1"], THRUST_INIT]);
    derivative!(t, 13, "rotor_2", "rad/s2", &[&["omega_2", "rotor_2"]], &[&["omega_2"], THRUST_INIT]);
    derivative!(t, 14, "rotor_3", "rad/s2", &[&["omega_3", "rotor_3"]], &[&["omega_3"], THRUST_INIT]);
    derivative!(t, 15, "rotor_4", "rad/s2", &[&["omega_4", "rotor_4"]], &[&["omega_4"], THRUST_INIT]);
}

/// The continuous states in the order of the state vector (`quadcore::Plant::state`), each
/// with its derivative's variable.
const STATES: [ContinuousState; 16] = {
    macro_rules! states {
        ($($name:literal),*) => {
            [$(ContinuousState { state: $name, derivative: concat!("der(", $name, ")") }),*]
        };
    }
    states!(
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
        "rotor_1",
        "rotor_2",
        "rotor_3",
        "rotor_4"
    )
};

impl Model for Plant {
    const PROVENANCE: fmi23_export::model::Provenance = fmi23_export::provenance!();
    const MODEL_IDENTIFIER: &'static str = "QuadrotorPlant";
    const GUID: &'static str = "{3f9a7b1c-2d4e-4f60-8a1b-9c8d7e6f5a4b}";
    const DESCRIPTION: &'static str = "Quadrotor Newton-Euler model (z up) with drag, \
        disturbance inputs and an optional X-configuration rotor mixer";
    const DOCUMENTATION: Documentation = super::doc::PLANT;

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Variables<Plant>> = OnceLock::new();
        TABLE.get_or_init(table).as_slice()
    }

    /// Pose, velocities, Euler-angle rates and the four rotor speeds: all 16, whatever the
    /// input mode. Without a motor lag the rotor speeds do not move (their derivatives are 0,
    /// as the co-simulation step leaves them).
    const CONTINUOUS_STATES: &'static [ContinuousState] = &STATES;

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(self.core.state.as_slice());
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.core.state.copy_from_slice(x);
        // As after a step: a parameter set from now on leaves the state where it is.
        self.started = true;
    }

    fn derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        dx.copy_from_slice(self.core.derivative(&self.core.state).as_slice());
        Ok(())
    }

    /// 1 for pose, velocities and rates (m, rad, m/s, rad/s), the default vehicle's hover
    /// speed for the rotors: constants, so they never change.
    fn nominals(&self, nominal: &mut [f64]) {
        let (body, rotors) = nominal.split_at_mut(12);
        body.fill(1.0);
        rotors.fill(quadcore::PlantParams::default().hover_speed());
    }

    fn apply_parameters(&mut self) -> Result<(), ModelError> {
        self.core.params.input_mode =
            InputMode::from_code(self.input_mode).ok_or_else(|| ModelError {
                variable: Some("input_mode"),
                message: format!(
                    "value {} is not 1 (thrust/torques) or 2 (rotor speeds)",
                    self.input_mode
                ),
            })?;
        self.core.params.validate().map_err(model_error)?;
        if !self.started {
            self.core.reset_state();
        }
        Ok(())
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        let before = self.core.state;
        if let Err(e) = self.core.step(h) {
            return Err(ModelError {
                variable: Some("max_substeps"),
                message: e.to_string(),
            });
        }
        self.started = true;
        if self.core.state.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            self.core.state = before;
            Err(ModelError {
                variable: None,
                message: format!("the state became non-finite in the step from t = {t}"),
            })
        }
    }
}
