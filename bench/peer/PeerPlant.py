"""The peer of QuadrotorPlant for the benchmarks: the same Newton-Euler quadrotor (z up, drag,
disturbance inputs, force/torque input mode) integrated by RK4 over ``ceil(h/max_substep)``
sub-steps, written in Python as a PythonFMU slave (``bench/pybench.py`` builds it).

Same variable names as QuadrotorPlant for the 14 inputs and 16 outputs the fmpy loop uses
(rotor speeds: accepted and ignored, force/torque mode only; ``rotor_*`` report the hover speed).
Plain floats and ``math``, which for a 12-element state beat numpy arrays (see PeerController).
"""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real

M, G = 2.0, 9.81
IX, IY, IZ = 1.25, 1.25, 2.5
K = (0.012, 0.012, 0.012, 0.011, 0.011, 0.011)
HOVER = math.sqrt(M * G / (4.0 * 8e-6))

INPUTS = ("thrust", "tau_x", "tau_y", "tau_z", "omega_1", "omega_2", "omega_3", "omega_4",
          "d_x", "d_y", "d_z", "d_phi", "d_theta", "d_psi")
OUTPUTS = ("x", "y", "z", "phi", "theta", "psi", "vx", "vy", "vz", "phi_dot", "theta_dot",
           "psi_dot")


def derivative(s, u):
    f, tx, ty, tz = u[0], u[1], u[2], u[3]
    d = u[8:14]
    sphi, cphi = math.sin(s[3]), math.cos(s[3])
    sth, cth = math.sin(s[4]), math.cos(s[4])
    spsi, cpsi = math.sin(s[5]), math.cos(s[5])
    vx, vy, vz, wp, wt, ws = s[6], s[7], s[8], s[9], s[10], s[11]
    return (
        vx, vy, vz, wp, wt, ws,
        (cphi * sth * cpsi + sphi * spsi) * f / M - K[0] / M * vx + d[0],
        (cphi * sth * spsi - sphi * cpsi) * f / M - K[1] / M * vy + d[1],
        cphi * cth * f / M - G - K[2] / M * vz + d[2],
        wt * ws * (IY - IZ) / IX + tx / IX - K[3] / IX * wp + d[3],
        wp * ws * (IZ - IX) / IY + ty / IY - K[4] / IY * wt + d[4],
        wp * wt * (IX - IY) / IZ + tz / IZ - K[5] / IZ * ws + d[5],
    )


class PeerPlant(Fmi2Slave):
    author = "Quadrotor FMU developers"
    description = "Benchmark peer: quadrotor plant with RK4 in Python (PythonFMU)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = [0.0] * len(INPUTS)
        self.s = (0.0,) * 12
        self.max_substep = 1e-3
        for i, name in enumerate(INPUTS):
            self.register_variable(Real(name, causality=Fmi2Causality.input,
                                        getter=lambda i=i: self.u[i],
                                        setter=lambda v, i=i: self.u.__setitem__(i, v)))
        for i, name in enumerate(OUTPUTS):
            self.register_variable(Real(name, causality=Fmi2Causality.output,
                                        getter=lambda i=i: self.s[i]))
        for j in range(1, 5):
            self.register_variable(Real(f"rotor_{j}", causality=Fmi2Causality.output,
                                        getter=lambda: HOVER))
        self.register_variable(Real("max_substep", causality=Fmi2Causality.parameter,
                                    variability=Fmi2Variability.tunable))

    def do_step(self, current_time, step_size):
        n = max(1, math.ceil(step_size / self.max_substep))
        dt = step_size / n
        u, s = self.u, self.s
        for _ in range(n):
            k1 = derivative(s, u)
            k2 = derivative(tuple(a + 0.5 * dt * b for a, b in zip(s, k1)), u)
            k3 = derivative(tuple(a + 0.5 * dt * b for a, b in zip(s, k2)), u)
            k4 = derivative(tuple(a + dt * b for a, b in zip(s, k3)), u)
            s = tuple(a + (b + 2.0 * c + 2.0 * d + e) * (dt / 6.0)
                      for a, b, c, d, e in zip(s, k1, k2, k3, k4))
        self.s = s
        return True
