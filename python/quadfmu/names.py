"""The FMU interface names (the four FMUs' contract) and the order this package uses them in."""

from __future__ import annotations

from types import MappingProxyType
from typing import Mapping

#: The six controller channels, in the order of design §5.
CHANNELS: tuple[str, ...] = ("x", "y", "z", "phi", "theta", "psi")

#: Plant outputs = the true pose and rates (the sensor's inputs; the controller's measurement
#: inputs have the same names and are fed by the sensor's ``measured.<name>``).
POSE: tuple[str, ...] = ("x", "y", "z", "phi", "theta", "psi")
RATES: tuple[str, ...] = ("vx", "vy", "vz", "phi_dot", "theta_dot", "psi_dot")
PLANT_OUTPUTS: tuple[str, ...] = POSE + RATES

#: QuadrotorSensor: its inputs (the plant's pose and rates, true) and its outputs, the measured
#: pose and rates in the same order; each ``measured.<name>`` feeds the controller's ``<name>``.
MEASURED_PREFIX = "measured."
SENSOR_INPUTS: tuple[str, ...] = PLANT_OUTPUTS
SENSOR_OUTPUTS: tuple[str, ...] = tuple(MEASURED_PREFIX + n for n in PLANT_OUTPUTS)
#: The sensor's noise parameters per axis (``sigma.<name>``, ``bias.<name>``) and its seed.
SENSOR_SIGMAS: tuple[str, ...] = tuple(f"sigma.{n}" for n in PLANT_OUTPUTS)
SENSOR_BIASES: tuple[str, ...] = tuple(f"bias.{n}" for n in PLANT_OUTPUTS)
SENSOR_SEED = "seed"

#: Reference inputs of the controller.
REFERENCE: tuple[str, ...] = ("x_ref", "y_ref", "z_ref", "psi_ref")

#: Controller inputs in the order the runner sets them: reference, pose, rates.
CONTROLLER_INPUTS: tuple[str, ...] = REFERENCE + POSE + RATES

#: Force/torque command (controller outputs and plant inputs).
COMMAND: tuple[str, ...] = ("thrust", "tau_x", "tau_y", "tau_z")
ROTOR_SPEEDS: tuple[str, ...] = ("omega_1", "omega_2", "omega_3", "omega_4")

#: Disturbance accelerations (plant inputs).
DISTURBANCE: tuple[str, ...] = tuple(f"d_{c}" for c in CHANNELS)

#: Plant inputs the runner sets every step (rotor speeds matter only in rotor-speed mode).
PLANT_INPUTS: tuple[str, ...] = COMMAND + ROTOR_SPEEDS + DISTURBANCE

ESO_POS: tuple[str, ...] = tuple(f"eso.{c}.pos" for c in CHANNELS)
ESO_VEL: tuple[str, ...] = tuple(f"eso.{c}.vel" for c in CHANNELS)
ESO_DIST: tuple[str, ...] = tuple(f"eso.{c}.dist" for c in CHANNELS)
SLIDING: tuple[str, ...] = tuple(f"s.{c}" for c in CHANNELS)

#: Controller outputs the loop logs first, in this order (the others follow, by value reference).
CONTROLLER_OUTPUTS: tuple[str, ...] = (
    COMMAND
    + ROTOR_SPEEDS
    + ("phi_d", "theta_d")
    + tuple(f"eso.{c}.{k}" for c in CHANNELS for k in ("pos", "vel", "dist"))
    + SLIDING
)

#: Columns of the true lumped disturbance computed in Python.
TRUE_LUMPED: tuple[str, ...] = tuple(f"D.{c}" for c in CHANNELS)

#: The plant's drag coefficients k1..k6 (its variable table declares them under these names).
PLANT_DRAG: tuple[str, ...] = tuple(f"k{i}" for i in range(1, 7))

#: Plant parameters read back after initialization (the true lumped disturbance needs them).
PLANT_PARAMETERS: tuple[str, ...] = (
    ("m", "g", "Ix", "Iy", "Iz", "l", "C_T", "C_M", "omega_min", "omega_max", "motor_tau")
    + PLANT_DRAG)
#: Integer plant parameters read back after initialization.
PLANT_INTEGERS: tuple[str, ...] = ("input_mode",)

#: Controller parameters read back after initialization: its model of the vehicle (the ESOs'
#: b0 per channel, the gravity feed-forward's mass and g).
CONTROLLER_PARAMETERS: tuple[str, ...] = ("mass", "g", "motor_tau", "l", "C_T", "C_M") + tuple(
    f"{c}.b0" for c in CHANNELS)
CONTROLLER_BOOLEANS: tuple[str, ...] = ("gravity_ff", "allocation")

#: QuadrotorScenario: its inputs (the plant's pose, the controller's command and rotor speeds)
#: in the order the loop sets them, and the outputs it reads at each communication point.
SCENARIO_INPUTS: tuple[str, ...] = POSE + COMMAND + ROTOR_SPEEDS
SCENARIO_OUTPUTS: tuple[str, ...] = REFERENCE + DISTURBANCE
#: Its online metrics (outputs; the metrics of the steps done).
ONLINE_METRICS: tuple[str, ...] = (
    "ise.x", "ise.y", "ise.z", "chatter", "peak_tilt", "max_error", "rms.x", "rms.y", "rms.z",
    "peak_thrust", "rms.norm", "rotor_jitter",
)

#: Controller selector values (the controller FMU's ``controller`` parameter).
CONTROLLERS: Mapping[str, int] = MappingProxyType({"cgnftsmc": 1, "nftsmc": 2, "pdeso": 3, "pid": 4})
CONTROLLER_LABELS: Mapping[int, str] = MappingProxyType(
    {1: "CGNFTSMC", 2: "NFTSMC", 3: "PD+ESO", 4: "PID-PID"}
)

#: Paper Table 3, ISE of x, y, z.
PAPER_ISE: Mapping[int, tuple[float, float, float]] = MappingProxyType({
    4: (1.403, 1.124, 14.61),
    2: (0.8643, 0.7155, 10.41),
    3: (2.092, 0.8809, 7.115),
    1: (0.4713, 0.3208, 1.287),
})

CONTROLLER_FMU = "QuadrotorController"
PLANT_FMU = "QuadrotorPlant"
#: The scenarios' reference and disturbance source with online metrics.
SCENARIO_FMU = "QuadrotorScenario"
#: The measured pose: plant pose and rates + bias + seeded Gaussian noise, to the controller.
SENSOR_FMU = "QuadrotorSensor"
#: The closed loop (scenario → controller ↔ sensor ↔ plant) as one container FMU.
LOOP_FMU = "QuadrotorLoop"
