//! The hand-written parts of each shipped FMU's `documentation/index.html`
//! ([`Model::DOCUMENTATION`](crate::fmi::model::Model::DOCUMENTATION)): what the README says about
//! using that FMU. The parameter tables and the variable table are generated from the variable
//! tables (`crates/fmi23-export/src/doc.rs`); the wiring diagram is `docs/img/wiring.svg`, generated from the
//! connection list of the loop by `python -m quadfmu.interop.wiring` and embedded here as it is.
//!
//! Each body is an XHTML fragment (the generator refuses one that is not well-formed). A
//! variable it names is written `<code class="var">name</code>`, `&lt;c&gt;` standing for each
//! channel `x y z phi theta psi`; tests/python/test_fmu_docs.py checks every such name against
//! the FMU's modelDescription.xml.

use crate::fmi::model::{DocSection, Documentation};

/// The loop's wiring section, the same in each FMU.
const WIRING: DocSection = DocSection {
    id: "wiring",
    title: "The closed loop",
    body: concat!(
        "<p>The four FMUs <code>QuadrotorScenario</code>, <code>QuadrotorSensor</code>, ",
        "<code>QuadrotorController</code> and <code>QuadrotorPlant</code> close the loop by name: ",
        "every input is fed by the output of the same name of another FMU (the scenario's ",
        "reference and disturbances, the plant's pose and rates, the controller's command), except ",
        "the controller's pose and rate inputs, which the sensor's <code>measured.&lt;name&gt;</code> ",
        "outputs feed (the scenario's metrics see the true pose). Any FMU may be replaced by your ",
        "own source of the same signals; with its default parameters the sensor passes the true ",
        "values through bit for bit. <code>QuadrotorLoop.fmu</code> (an FMU container) and ",
        "<code>QuadrotorLoop.ssp</code> (SSP 1.0) ship this wiring ready made.</p>\n",
        include_str!("../../docs/img/wiring.svg"),
        "<p>Step every FMU with the same communication step h. The sensor and the controller have ",
        "direct feedthrough and the plant and scenario have none, so a master that orders by ",
        "dependencies (plant and scenario outputs, then sensor, then controller, then plant ",
        "inputs) has no delay; a Jacobi master (every FMU stepped on the outputs of the previous ",
        "step: libcosim, fmpy's SSP master) measures the pose one step late and applies the ",
        "command one step late.</p>"
    ),
};

/// Frames, angles, rates, rotors and signs: what a master wiring these FMUs to other models
/// must match, the same in each FMU and at the top of `docs/interface.md`. Every statement is
/// what `quadcore` computes: `plant.rs` (the equations, the state order), `mixer.rs` (rotor
/// positions, the yaw-torque signs), `controller.rs` (`thrust_force`, `invert`, the errors).
/// Plain `<code>` only (no `class="var"`): the section is on every page, and not every FMU has
/// every name.
pub const CONVENTIONS: DocSection = DocSection {
    id: "conventions",
    title: "Frames and conventions",
    body: concat!(
        "<ul>\n",
        "<li><b>World frame: z up.</b> Inertial, right-handed, x and y horizontal, z up: gravity ",
        "acts along −z (z̈ = cφ cθ·f/m − g − …). Positions <code>x y z</code> and the reference ",
        "<code>x_ref y_ref z_ref</code> in m; velocities <code>vx vy vz</code> are ẋ ẏ ż in this ",
        "frame (not the body frame), m/s.</li>\n",
        "<li><b>Body frame: x forward, y left, z up</b> along the thrust: the thrust f acts along ",
        "body +z, so in the world frame it is R·e3·f = ((cφ sθ cψ + sφ sψ)·f, ",
        "(cφ sθ sψ − sφ cψ)·f, cφ cθ·f).</li>\n",
        "<li><b>Attitude: ZYX Euler angles</b>, in rad: yaw ψ about z, then pitch θ about the new ",
        "y, then roll φ about the new x; R = Rz(ψ)·Ry(θ)·Rx(φ) turns body vectors into world ",
        "vectors. Positive φ lifts the left side, positive θ lowers the nose. ψ is not wrapped: ",
        "the plant integrates it continuously and the controller subtracts ψ from its filtered ",
        "ψ_ref without wrapping, so give <code>psi_ref</code> and <code>psi</code> continuous ",
        "(unwrapped).</li>\n",
        "<li><b>Rates are Euler-angle rates, not body rates.</b> <code>phi_dot theta_dot ",
        "psi_dot</code> are φ̇ θ̇ ψ̇, the time derivatives of <code>phi theta psi</code> (rad/s); ",
        "they equal the body rates p q r only at level attitude (φ = θ = 0). The plant's ",
        "rotational equations (the paper's) apply the torques to the Euler-angle accelerations, ",
        "φ̈ = θ̇ψ̇(Iy − Iz)/Ix + τx/Ix − …, and every law controls φ, θ, ψ as double integrators. ",
        "From a gyro's body rates: φ̇ = p + (q sφ + r cφ)·tan θ, θ̇ = q cφ − r sφ, ",
        "ψ̇ = (q sφ + r cφ)/cos θ.</li>\n",
        "<li><b>Torques</b> <code>tau_x tau_y tau_z</code> (N·m) act about the body x (roll), ",
        "y (pitch) and z (yaw) axes, with the angles' signs: positive τx raises φ.</li>\n",
        "<li><b>Rotors: X configuration</b>, arms at 45° to the body axes, at (x, y) = ",
        "1 front right (+l/√2, −l/√2), 2 rear right (−l/√2, −l/√2), 3 rear left (−l/√2, +l/√2), ",
        "4 front left (+l/√2, +l/√2); <code>omega_1</code> … <code>omega_4</code> and ",
        "<code>rotor_1</code> … <code>rotor_4</code> in that order, rad/s. Each gives thrust ",
        "C_T·ϖ² up and a yaw torque of +C_M·ϖ² (rotors 1 and 3) or −C_M·ϖ² (rotors 2 and 4): ",
        "a rotor's drag torque on the body opposes its spin, so 1 and 3 spin clockwise seen from ",
        "above, 2 and 4 counter-clockwise.</li>\n",
        "<li><b>Errors</b> are reference − measurement, per channel, in the laws and the ",
        "metrics. <b>Disturbances</b> <code>d_x d_y d_z</code> (m/s², world frame) and ",
        "<code>d_phi d_theta d_psi</code> (rad/s²) are accelerations added to ẍ ÿ z̈ and to ",
        "φ̈ θ̈ ψ̈.</li>\n",
        "<li><b>Units</b>: SI (m, s, kg, N, N·m), angles in rad, rotor speeds in rad/s; each ",
        "variable's unit is in the table below.</li>\n",
        "</ul>",
    ),
};

/// The status section: model-specific items (string literals), then the semantics common to
/// the three FMUs.
macro_rules! status {
    ($($extra:literal),* $(,)?) => {
        DocSection {
            id: "status",
            title: "Status semantics",
            body: concat!(
                "<ul>",
                $($extra,)*
            "<li><code>fmi2Discard</code>: a value refused while stepping (an invalid tunable ",
            "parameter, a NaN or infinite input), logged with the variable and the rule; the instance is ",
            "unchanged and goes on. One <code>fmi2Set*</code> call is one transaction: the parameters it ",
            "changes are validated together and, if refused, all keep their old values. Also the status ",
            "of a <code>fmi2Get*Status</code> kind this FMU does not provide.</li>",
            "<li><code>fmi2Error</code>: invalid start values at <code>fmi2ExitInitializationMode</code>; ",
            "an illegal call sequence, an unknown value reference, setting an output or a fixed ",
            "parameter after initialisation, a bad communication point or step; a call from inside a ",
            "logger callback (unlogged). Logged otherwise.</li>",
            "<li><code>fmi2Fatal</code>: a panic inside the model; the process lives, the instance ",
            "refuses every further call but <code>fmi2FreeInstance</code>.</li>",
            "<li>No output is ever read as NaN or ±inf. The FMU state can be got, set and serialized ",
            "(versioned, CRC-checked; a corrupt or foreign buffer gives <code>fmi2Error</code>).</li>",
                "</ul>"
            ),
        }
    };
}

const CONTROLLER_ABOUT: &str = concat!(
    "<p>A sampled-data quadrotor controller: per channel <code>x y z</code> (virtual forces) and ",
    "<code>phi theta psi</code> (torques) a tracking differentiator (TD) smooths the reference ",
    "and gives its derivatives, a linear extended state observer (ESO) estimates the rate and ",
    "the lumped disturbance, and a non-singular fast terminal sliding-mode law (NFTSMC) computes ",
    "the command. The X, Y, Z virtual forces are inverted exactly into thrust and the desired ",
    "roll and pitch, which feed the attitude channels.</p>",
    "<p><code class=\"var\">controller</code> selects the law: 1 CGNFTSMC (TD + ESO + NFTSMC, ",
    "default), 2 NFTSMC without ESO (measured rates, D̂ = 0), 3 PD+ESO (ADRC), 4 PID-PID. Laws 1 ",
    "and 3 read the pose only (the ESO replaces the velocity measurement); 2 and 4 also read ",
    "<code>vx vy vz phi_dot theta_dot psi_dot</code>.</p>",
    "<p>Inputs: the reference <code>x_ref y_ref z_ref psi_ref</code> (its derivatives come from ",
    "the TDs), the measured pose <code>x y z phi theta psi</code> and rates. Outputs: ",
    "<code>thrust tau_x tau_y tau_z</code> (for the plant's force/torque mode) and ",
    "<code>omega_1 … omega_4</code> (rotor speeds from the mixer, for its rotor-speed mode), ",
    "<code>phi_d theta_d</code>, the virtual forces <code>u_x u_y u_z</code>, the ESO estimates ",
    "<code>eso.&lt;c&gt;.pos/vel/dist</code> and the sliding variables <code>s.&lt;c&gt;</code>. ",
    "Its nominal model (<code class=\"var\">mass</code>, <code class=\"var\">g</code>, ",
    "<code class=\"var\">&lt;c&gt;.b0</code>, the mixer's <code class=\"var\">l</code>, ",
    "<code class=\"var\">C_T</code>, <code class=\"var\">C_M</code>) should match the vehicle.</p>"
);

const CONTROLLER_LAWS: &str = concat!(
    "<p>Per channel, e = reference − measurement, ė from the ESO (ė = v2 − ẑ2), ",
    "sig(x, a) = sign(x)|x|^a, sat(S, δ) = clamp(S/δ, −1, 1), sign(0) = 0.</p>",
    "<p>How these laws correct the paper's (its garbled control law, its attitude exponents), ",
    "and why: the repository's design document, <code>docs/design.md</code> §3.</p>",
    "<pre>",
    "TD (Han's fhan, two in cascade: (v1, v2) track the reference, (v3, v4) track v2)\n",
    "  x1 += h·x2;  x2 += h·fhan(x1 − v, x2, r, max(h0, h))\n",
    "ESO (bandwidth ωo; model η̈ = b0·u + D)\n",
    "  ε = y − ẑ1;  ẑ1' = ẑ2 + 3ωo·ε;  ẑ2' = ẑ3 + b0·u + 3ωo²·ε;  ẑ3' = ωo³·ε;  D̂ = ẑ3\n",
    "NFTSM surface\n",
    "  S = e + α·sig(e, m/n) + β·sig(ė, p/q)      (1 &lt; p/q &lt; 2, m/n ≥ p/q, odd integers)\n",
    "CGNFTSMC (law 1; law 2 the same with measured rates and D̂ = 0)\n",
    "  u = (1/b0)·[v4 − D̂ + k1·S + k2·sat(S, δ) + (q/(β·p))·sig(ė, 2 − p/q)·(1 + α(m/n)|e|^(m/n − 1))]\n",
    "PD+ESO (law 3)\n",
    "  u = (v4 + kp·e + kd·ė − D̂)/b0,  kp = ωc²,  kd = 2ωc\n",
    "PID-PID (law 4; derivative on the measured rate, conditional integration and a clamp)\n",
    "  u = (v4 + kp·e + ki·∫e + kd·(v2 − measured rate))/b0\n",
    "Inversion (X, Y, Z virtual forces u = (ux, uy, uz), gravity fed forward: uz += m·g)\n",
    "  f = ‖u‖;  θd = atan2(ux·cψd + uy·sψd, uz);  φd = asin((ux·sψd − uy·cψd)/f)",
    "</pre>",
    "<table><thead><tr><th>symbol</th><th>parameter</th><th>where</th></tr></thead><tbody>",
    "<tr class=\"symbol\"><td>r</td><td><code class=\"var\">&lt;c&gt;.td.r1</code> (first TD), ",
    "<code class=\"var\">&lt;c&gt;.td.r2</code> (second TD)</td><td>TD fhan speed factor</td></tr>",
    "<tr class=\"symbol\"><td>h0</td><td><code class=\"var\">&lt;c&gt;.td.h0</code></td>",
    "<td>TD fhan filter factor (max(h0, h) is used)</td></tr>",
    "<tr class=\"symbol\"><td>ωo</td><td><code class=\"var\">&lt;c&gt;.omega_o</code></td>",
    "<td>ESO bandwidth (<code class=\"var\">eso_method</code>: 1 ZOH, any step; 2 Euler, ",
    "ωo·h &lt; 2)</td></tr>",
    "<tr class=\"symbol\"><td>b0</td><td><code class=\"var\">&lt;c&gt;.b0</code></td>",
    "<td>ESO and laws: nominal input gain (1/m, 1/I)</td></tr>",
    "<tr class=\"symbol\"><td>α</td><td><code class=\"var\">&lt;c&gt;.alpha</code></td>",
    "<td>NFTSM surface</td></tr>",
    "<tr class=\"symbol\"><td>β</td><td><code class=\"var\">&lt;c&gt;.beta</code></td>",
    "<td>NFTSM surface</td></tr>",
    "<tr class=\"symbol\"><td>m/n</td><td><code class=\"var\">&lt;c&gt;.m</code> / ",
    "<code class=\"var\">&lt;c&gt;.n</code></td><td>NFTSM surface exponent of e</td></tr>",
    "<tr class=\"symbol\"><td>p/q</td><td><code class=\"var\">&lt;c&gt;.p</code> / ",
    "<code class=\"var\">&lt;c&gt;.q</code></td><td>NFTSM surface exponent of ė (set both in ",
    "one call)</td></tr>",
    "<tr class=\"symbol\"><td>k1</td><td><code class=\"var\">&lt;c&gt;.k1</code></td>",
    "<td>reaching law, linear gain</td></tr>",
    "<tr class=\"symbol\"><td>k2</td><td><code class=\"var\">&lt;c&gt;.k2</code></td>",
    "<td>reaching law, switching gain</td></tr>",
    "<tr class=\"symbol\"><td>δ</td><td><code class=\"var\">&lt;c&gt;.delta</code></td>",
    "<td>reaching law, boundary layer of sat(S, δ)</td></tr>",
    "<tr class=\"symbol\"><td>ωc</td><td><code class=\"var\">&lt;c&gt;.omega_c</code></td>",
    "<td>PD+ESO bandwidth</td></tr>",
    "<tr class=\"symbol\"><td>kp</td><td><code class=\"var\">&lt;c&gt;.pid.kp</code></td>",
    "<td>PID-PID</td></tr>",
    "<tr class=\"symbol\"><td>ki</td><td><code class=\"var\">&lt;c&gt;.pid.ki</code> (clamp ",
    "<code class=\"var\">&lt;c&gt;.pid.i_limit</code>)</td><td>PID-PID</td></tr>",
    "<tr class=\"symbol\"><td>kd</td><td><code class=\"var\">&lt;c&gt;.pid.kd</code></td>",
    "<td>PID-PID</td></tr>",
    "<tr class=\"symbol\"><td>m, g</td><td><code class=\"var\">mass</code>, ",
    "<code class=\"var\">g</code> (<code class=\"var\">gravity_ff</code>)</td>",
    "<td>gravity feed-forward</td></tr>",
    "<tr class=\"symbol\"><td>f, φd, θd limits</td><td><code class=\"var\">limits.thrust_min</code>, ",
    "<code class=\"var\">limits.thrust_max</code>, <code class=\"var\">limits.tilt_max</code>, ",
    "<code class=\"var\">limits.torque_max_x</code> …</td><td>inversion and torque limits; the ",
    "ESOs see the limited values</td></tr>",
    "</tbody></table>",
    "<p><code>&lt;c&gt;</code> is one of <code>x y z phi theta psi</code>. With ",
    "<code class=\"var\">allocation</code> on, rotor speeds are allocated inside ",
    "[<code class=\"var\">omega_min</code>, <code class=\"var\">omega_max</code>] (roll and pitch ",
    "first, then thrust, yaw last) and the ESOs see what those rotors deliver (through ",
    "<code class=\"var\">motor_tau</code>).</p>"
);

const CONTROLLER_SAMPLING: &str = concat!(
    "<p>The controller is a sampled-data block with direct feedthrough; its sampling period is ",
    "the communication step h. After <code>fmi2SetReal</code> of its inputs at t, ",
    "<code>fmi2GetReal</code> returns the command for [t, t + h) computed from them; ",
    "<code>fmi2DoStep(t, h)</code> then advances the TD and ESO states. Until an input or a ",
    "parameter is set again the outputs hold that command (zero-order hold), so a master that ",
    "reads the outputs right after each step gets the command of the inputs it set.</p>",
    "<p>The step may change between calls; the TDs use max(h0, h); with ",
    "<code class=\"var\">eso_method</code> = 2 a step with ωo·h ≥ 2 is refused. Tunable ",
    "parameters may change between steps and act from the next output; fixed ones ",
    "(<code class=\"var\">controller</code>, <code class=\"var\">eso_method</code>, ",
    "<code class=\"var\">allocation</code> …) only before initialisation. While the measured pose ",
    "repeats bit for bit (a held sensor value) the controller runs on its ESOs' prediction.</p>",
    "<p>The output dependencies below hold for every law: the ModelStructure cannot depend on ",
    "the fixed <code class=\"var\">controller</code>, so it declares the union of the four. ",
    "Laws 1 and 3 never read the rate inputs <code>vx vy vz phi_dot theta_dot psi_dot</code>; ",
    "laws 2 and 4 read them with direct feedthrough.</p>"
);

const PLANT_ABOUT: &str = concat!(
    "<p>The paper's Newton–Euler quadrotor, z up, with linear drag and disturbance ",
    "accelerations. Inputs: either thrust and torques <code>thrust tau_x tau_y tau_z</code> ",
    "(<code class=\"var\">input_mode</code> 1, default, as the paper simulates) or the rotor ",
    "speeds <code>omega_1 … omega_4</code> through an X-configuration mixer (",
    "<code class=\"var\">input_mode</code> 2, with rotor limits and an optional motor lag); ",
    "disturbances <code>d_x d_y d_z d_phi d_theta d_psi</code>. Outputs: the pose ",
    "<code>x y z phi theta psi</code>, the rates <code>vx vy vz phi_dot theta_dot psi_dot</code> ",
    "and the actual rotor speeds <code>rotor_1 … rotor_4</code>.</p>"
);

const PLANT_MODEL: &str = concat!(
    "<pre>",
    "ẍ = (cφ sθ cψ + sφ sψ)·f/m − k1/m·ẋ + d1        φ̈ = θ̇ψ̇(Iy − Iz)/Ix + τx/Ix − k4/Ix·φ̇ + d4\n",
    "ÿ = (cφ sθ sψ − sφ cψ)·f/m − k2/m·ẏ + d2        θ̈ = φ̇ψ̇(Iz − Ix)/Iy + τy/Iy − k5/Iy·θ̇ + d5\n",
    "z̈ = (cφ cθ)·f/m − g − k3/m·ż + d3               ψ̈ = φ̇θ̇(Ix − Iy)/Iz + τz/Iz − k6/Iz·ψ̇ + d6\n",
    "mixer (rotors 1 front right, 2 rear right, 3 rear left, 4 front left; 1, 3 one way, 2, 4 the other)\n",
    "  f = C_T·Σϖi²;  τx = (√2/2)·l·C_T·(−ϖ1² − ϖ2² + ϖ3² + ϖ4²)\n",
    "  τy = (√2/2)·l·C_T·(−ϖ1² + ϖ2² + ϖ3² − ϖ4²);  τz = C_M·(ϖ1² − ϖ2² + ϖ3² − ϖ4²)",
    "</pre>",
    "<p>How this corrects the paper's model (the z sign, the arm length in τx, τy, the ",
    "singular mixer): the repository's design document, <code>docs/design.md</code> §2.</p>",
    "<table><thead><tr><th>symbol</th><th>parameter or input</th></tr></thead><tbody>",
    "<tr class=\"symbol\"><td>m, g</td><td><code class=\"var\">m</code>, <code class=\"var\">g</code></td></tr>",
    "<tr class=\"symbol\"><td>Ix, Iy, Iz</td><td><code class=\"var\">Ix</code>, ",
    "<code class=\"var\">Iy</code>, <code class=\"var\">Iz</code></td></tr>",
    "<tr class=\"symbol\"><td>k1 … k6</td><td><code class=\"var\">k1</code> … ",
    "<code class=\"var\">k6</code></td></tr>",
    "<tr class=\"symbol\"><td>l, C_T, C_M</td><td><code class=\"var\">l</code>, ",
    "<code class=\"var\">C_T</code>, <code class=\"var\">C_M</code></td></tr>",
    "<tr class=\"symbol\"><td>ϖ limits, motor lag</td><td><code class=\"var\">omega_min</code>, ",
    "<code class=\"var\">omega_max</code>, <code class=\"var\">motor_tau</code></td></tr>",
    "<tr class=\"symbol\"><td>f, τx, τy, τz</td><td>inputs <code class=\"var\">thrust</code>, ",
    "<code class=\"var\">tau_x</code>, <code class=\"var\">tau_y</code>, <code class=\"var\">tau_z</code></td></tr>",
    "<tr class=\"symbol\"><td>d1 … d6</td><td>inputs <code class=\"var\">d_x</code> … ",
    "<code class=\"var\">d_psi</code></td></tr>",
    "<tr class=\"symbol\"><td>initial state</td><td><code class=\"var\">init.x</code> … ",
    "<code class=\"var\">init.psi_dot</code></td></tr>",
    "</tbody></table>"
);

const PLANT_SAMPLING: &str = concat!(
    "<p>No direct feedthrough: the outputs are the state at the communication point. ",
    "<code>fmi2DoStep(t, h)</code> holds the inputs over [t, t + h) (zero-order hold) and ",
    "integrates with RK4 in ceil(h/<code class=\"var\">max_substep</code>) equal sub-steps; a ",
    "step needing more than <code class=\"var\">max_substeps</code> is refused with ",
    "<code>fmi2Error</code>, so every call returns in bounded time. In rotor-speed mode the motor ",
    "lag is solved exactly, so no <code class=\"var\">motor_tau</code> is too short. Any ",
    "communication step is accepted; the tunable parameters act from the next step.</p>"
);

const PLANT_MODEL_EXCHANGE: &str = concat!(
    "<p>The same FMU is a Model Exchange FMU too, so a tool can integrate the rigid body with its ",
    "own solver. Its 16 continuous states are the outputs <code class=\"var\">x</code> … ",
    "<code class=\"var\">psi_dot</code> and <code class=\"var\">rotor_1</code> … ",
    "<code class=\"var\">rotor_4</code>, in the table's order, their derivatives the locals ",
    "<code class=\"var\">der(x)</code> … <code class=\"var\">der(rotor_4)</code>. The rotor speeds ",
    "move only with the motor lag (<code class=\"var\">input_mode</code> 2, ",
    "<code class=\"var\">motor_tau</code> &gt; 0); otherwise their derivatives are 0. Nominal ",
    "values: 1, and the default vehicle's hover speed for the rotors. No event indicators and ",
    "nothing discrete; tunable parameters may be set in Event Mode. The derivatives are those the ",
    "co-simulation step integrates: classical RK4 on them reproduces <code>fmi2DoStep</code> bit ",
    "for bit.</p>"
);

const SCENARIO_ABOUT: &str = concat!(
    "<p>The scenarios' reference and disturbance profiles, and online metrics, so a closed loop ",
    "runs in any FMI tool with no script. <code class=\"var\">scenario</code>: 1 paper (helix ",
    "x = cos 0.5t, y = sin 0.5t, z = 0.2t + 2, ψ = π/3, with the paper's disturbances, 40 s), 2 ",
    "hover, 3 step, 4 figure-eight, 5 gusts, 6 random (<code class=\"var\">stop_time</code> is ",
    "each one's horizon). <code class=\"var\">disturbance</code> switches the disturbance outputs ",
    "off, <code class=\"var\">disturbance_gain</code> scales them.</p>",
    "<p>6 random: per axis x, y, z, ψ the hover point (0, 0, 1, 0) plus σ(t) times a sum of three ",
    "sinusoids a·sin(ωt + φ), drawn from <code class=\"var\">seed</code> (xoshiro256** seeded by ",
    "SplitMix64: the same trajectory on every platform). σ is a C∞ smooth step from 0 at t = 0 ",
    "to 1 at t = 8 s, so the reference starts at the hover point at rest; ω in [0.2, 1.2) rad/s ",
    "(ψ [0.1, 0.6)), and the amplitudes scaled so that per axis Σ|a| ≤ 1 m (z 0.3 m, ψ 0.3 rad), ",
    "Σ|a|ω ≤ 0.8 m/s (z 0.3, ψ 0.2 rad/s) and Σ|a|ω² ≤ 0.8 m/s² (z 0.4, ψ 0.15 rad/s²). No ",
    "disturbance; 40 s.</p>",
    "<p>Outputs: <code>x_ref y_ref z_ref psi_ref</code> (to the controller), ",
    "<code>d_x … d_psi</code> (to the plant) and the metrics. Inputs: the plant's pose ",
    "<code>x y z phi theta psi</code> and the controller's <code>thrust tau_x tau_y tau_z</code> ",
    "and <code>omega_1 … omega_4</code>.</p>"
);

const SCENARIO_METRICS: &str = concat!(
    "<pre>",
    "ise.x = Σ (x_ref(t_k) − x_k)²·h over the steps t_k ∈ [0, stop)   (likewise y, z)\n",
    "chatter = mean over t_k ≥ chatter_start, k ≥ 1, of |Δτx| + |Δτy| + |Δτz| between steps\n",
    "rotor_jitter = mean over the same steps of Σ_i |Δω_i|   (rotor-speed mode's chatter, rad/s)\n",
    "rms.x = sqrt(mean (x_ref − x)²) over t_k ≥ rms_start;  peak_tilt = max acos(cφ·cθ)\n",
    "rms.norm = sqrt(mean |e|²) over t_k ≥ rms_start, |e| the position error norm\n",
    "max_error = max |e| over x, y, z;  peak_thrust = max thrust",
    "</pre>",
    "<p>Windows: <code class=\"var\">chatter_start</code> (3 s), <code class=\"var\">rms_start</code> ",
    "(10 s). Metric outputs: <code class=\"var\">ise.x</code> <code class=\"var\">ise.y</code> ",
    "<code class=\"var\">ise.z</code> <code class=\"var\">chatter</code> ",
    "<code class=\"var\">peak_tilt</code> <code class=\"var\">max_error</code> ",
    "<code class=\"var\">rms.x</code> <code class=\"var\">rms.y</code> <code class=\"var\">rms.z</code> ",
    "<code class=\"var\">peak_thrust</code> <code class=\"var\">rms.norm</code> ",
    "<code class=\"var\">rotor_jitter</code>; 0 while a window has no sample. Tuning protocol 2 ",
    "(design §9) reads its objectives from them: f1 from <code>rms.norm</code>, f2 from ",
    "<code>chatter</code> (<code>rotor_jitter</code> in rotor-speed mode).</p>"
);

const SCENARIO_SAMPLING: &str = concat!(
    "<p>No direct feedthrough: the outputs are the reference and disturbance at the ",
    "communication point (the start time, then t + h after <code>fmi2DoStep(t, h)</code>) and ",
    "the metrics of the steps done. Each <code>fmi2DoStep(t_k, h)</code> samples the inputs held ",
    "at t_k against the reference at t_k (the rectangle rule of the ISE), so set the pose and ",
    "command of t_k before stepping: a master that steps the plant first would misalign the ",
    "samples by one step.</p>"
);

const SENSOR_ABOUT: &str = concat!(
    "<p>The measured pose: between the plant and the controller, it adds to each of the twelve ",
    "true values (inputs <code>x y z phi theta psi vx vy vz phi_dot theta_dot psi_dot</code>, the ",
    "plant's outputs) a constant bias and Gaussian noise, and outputs the sum as ",
    "<code>measured.x</code> … <code>measured.psi_dot</code>, which feed the controller's inputs of ",
    "the same axis. Per axis <code class=\"var\">sigma.x</code> … <code class=\"var\">sigma.psi_dot</code> ",
    "(standard deviation) and <code class=\"var\">bias.x</code> … <code class=\"var\">bias.psi_dot</code>; ",
    "<code class=\"var\">seed</code> selects the noise stream. With every sigma and bias 0 (the ",
    "default) the outputs are the inputs, bit for bit.</p>"
);

const SENSOR_NOISE: &str = concat!(
    "<pre>",
    "measured.a(t_k) = a(t_k) + bias.a + sigma.a·z(12k + i)     a = the i-th axis, i = 0 … 11\n",
    "z(0), z(1), … : N(0, 1) by Marsaglia's polar method over xoshiro256**, seeded by SplitMix64(seed)",
    "</pre>",
    "<p>Twelve deviates per communication step, in the axis order above, whatever the sigmas: the ",
    "noise on one axis does not change when another axis's sigma does. The generator is integer ",
    "arithmetic and the sampler uses only IEEE operations, <code>sqrt</code> and a logarithm ",
    "compiled into the binary, so the linux64 and win64 binaries give the same numbers for the ",
    "same seed. No latency is modelled.</p>"
);

const SENSOR_SAMPLING: &str = concat!(
    "<p>Direct feedthrough, sampled once per step: the outputs are the inputs as last set plus ",
    "the error of the current sample. <code>fmi2DoStep(t_k, h)</code> ends sample k and draws ",
    "sample k + 1 but leaves the outputs as they are (zero-order hold), so a master may read them ",
    "either after setting the inputs of t_k or after the step: both give the measurement of ",
    "t_k. Set the inputs once per step (the error changes only at a step). The stream restarts ",
    "from <code class=\"var\">seed</code> at initialisation, at <code>fmi2Reset</code> and in a ",
    "new instance; the FMU state (get, set, serialize) carries it. The sigmas and biases are ",
    "tunable (they scale the same stream from the next output on); the seed is fixed.</p>"
);

/// `QuadrotorController`'s page.
pub const CONTROLLER: Documentation = Documentation {
    sections: &[
        DocSection {
            id: "about",
            title: "What it does",
            body: CONTROLLER_ABOUT,
        },
        CONVENTIONS,
        WIRING,
        DocSection {
            id: "laws",
            title: "Laws, symbols and parameters",
            body: CONTROLLER_LAWS,
        },
        DocSection {
            id: "sampling",
            title: "Sampling",
            body: CONTROLLER_SAMPLING,
        },
        status!(
            "<li><code>fmi2Discard</code> from <code>fmi2Set*</code> also for a gain that breaks ",
            "a law's rule (p/q outside (1, 2), m/n &lt; p/q, an even exponent, a non-positive ",
            "gain): the message names the variable and the rule.</li>",
            "<li><code>fmi2Error</code> from <code>fmi2DoStep</code> for a step the ESO cannot take ",
            "(Euler with ωo·h ≥ 2).</li>",
        ),
    ],
    parameter_groups: &[
        ("limits.", "Limits"),
        ("x.", "Channel x"),
        ("y.", "Channel y"),
        ("z.", "Channel z"),
        ("phi.", "Channel phi"),
        ("theta.", "Channel theta"),
        ("psi.", "Channel psi"),
    ],
    other_parameters: "Law selection, nominal model, mixer and allocation",
};

/// `QuadrotorPlant`'s page.
pub const PLANT: Documentation = Documentation {
    sections: &[
        DocSection {
            id: "about",
            title: "What it does",
            body: PLANT_ABOUT,
        },
        CONVENTIONS,
        WIRING,
        DocSection {
            id: "laws",
            title: "Model, symbols and parameters",
            body: PLANT_MODEL,
        },
        DocSection {
            id: "sampling",
            title: "Sampling",
            body: PLANT_SAMPLING,
        },
        DocSection {
            id: "model-exchange",
            title: "Model Exchange",
            body: PLANT_MODEL_EXCHANGE,
        },
        status!(),
    ],
    parameter_groups: &[("init.", "Initial state")],
    other_parameters: "Vehicle, drag, actuators and integration",
};

/// `QuadrotorScenario`'s page.
pub const SCENARIO: Documentation = Documentation {
    sections: &[
        DocSection {
            id: "about",
            title: "What it does",
            body: SCENARIO_ABOUT,
        },
        CONVENTIONS,
        WIRING,
        DocSection {
            id: "laws",
            title: "Metrics",
            body: SCENARIO_METRICS,
        },
        DocSection {
            id: "sampling",
            title: "Sampling",
            body: SCENARIO_SAMPLING,
        },
        status!(),
    ],
    parameter_groups: &[],
    other_parameters: "Scenario and metric windows",
};

/// `QuadrotorSensor`'s page.
pub const SENSOR: Documentation = Documentation {
    sections: &[
        DocSection {
            id: "about",
            title: "What it does",
            body: SENSOR_ABOUT,
        },
        CONVENTIONS,
        WIRING,
        DocSection {
            id: "laws",
            title: "Noise model",
            body: SENSOR_NOISE,
        },
        DocSection {
            id: "sampling",
            title: "Sampling",
            body: SENSOR_SAMPLING,
        },
        status!(
            "<li><code>fmi2Discard</code> from <code>fmi2Set*</code> also for a negative sigma or ",
            "one above 1e6, or a bias beyond ±1e6: the message names the variable.</li>",
        ),
    ],
    parameter_groups: &[
        ("sigma.", "Noise (standard deviation per axis)"),
        ("bias.", "Bias per axis"),
    ],
    other_parameters: "Noise stream",
};
