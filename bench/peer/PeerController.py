"""The peer of QuadrotorController for the benchmarks: the CGNFTSMC law (TD + ZOH ESO + NFTSMC per
channel, exact inversion, limits, mixer) with the FMU's default parameters, written in Python
as a PythonFMU slave. ``bench/pybench.py`` builds it with ``pythonfmu build -f`` into
``target/bench/fmu/PeerController.fmu``.

Same variable names as QuadrotorController for the inputs and the 37 Real outputs the fmpy loop
reads, the same sampling (outputs computed from the inputs set at t, held after ``fmi2DoStep``),
the same arithmetic in the same order as ``crates/quadcore`` (only CGNFTSMC; no frozen-measurement
bridge, no allocation). Plain floats and ``math``: for six scalar channels that is faster than
numpy, whose per-call overhead is larger than each operation here.
"""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Real

H_DEFAULT = 1e-3
MASS, G = 2.0, 9.81
THRUST_MIN, THRUST_MAX = 2.0, 40.0
TILT_MAX = math.radians(35.0)
TORQUE_MAX = 1000.0
L_ARM, C_T, C_M, OMEGA_MAX = 0.25, 8e-6, 5e-7, 1500.0
ARM = (1.0 / math.sqrt(2.0)) * L_ARM * C_T


def _pos(k1):
    # td r1, r2, h0; eso omega_o, b0; tsm alpha, beta, m/n, p/q, k1, k2, delta
    return (30.0, 300.0, 0.002, 25.0, 0.5, 1.0, 1.0, 5 / 3, 7 / 5, k1, 1.0, 0.05)


def _att(k1, omega_o, b0, r1, h0):
    return (r1, 10.0 * r1, h0, omega_o, b0, 0.07, 0.06, 5 / 3, 7 / 5, k1, 3.0, 0.05)


CHANNELS = (_pos(0.2), _pos(0.4), _pos(1.0), _att(40.0, 50.0, 0.8, 200.0, 0.03),
            _att(40.0, 50.0, 0.8, 200.0, 0.03), _att(15.0, 20.0, 0.4, 4.0, 0.005))

INPUTS = ("x_ref", "y_ref", "z_ref", "psi_ref", "x", "y", "z", "phi", "theta", "psi",
          "vx", "vy", "vz", "phi_dot", "theta_dot", "psi_dot")
NAMES = ("x", "y", "z", "phi", "theta", "psi")
OUTPUTS = (("thrust", "tau_x", "tau_y", "tau_z", "omega_1", "omega_2", "omega_3", "omega_4",
            "phi_d", "theta_d")
           + tuple(f"eso.{c}.{k}" for c in NAMES for k in ("pos", "vel", "dist"))
           + tuple(f"s.{c}" for c in NAMES) + ("u_x", "u_y", "u_z"))


def sign(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


def sig(x, a):
    return sign(x) * math.pow(abs(x), a)


def fsg(x, d):
    return (sign(x + d) - sign(x - d)) * 0.5


def fhan(x1, x2, r, h0):
    d = r * h0 * h0
    a0 = h0 * x2
    y = x1 + a0
    a1 = math.sqrt(d * (d + 8.0 * abs(y)))
    a2 = a0 + sign(y) * (a1 - d) * 0.5
    fy = fsg(y, d)
    a = (a0 + y) * fy + a2 * (1.0 - fy)
    fa = fsg(a, d)
    return -r * (a / d) * fa - r * sign(a) * (1.0 - fa)


def zoh_gain(w, h):
    b = math.exp(-w * h)
    ob = 1.0 - b
    return (1.0 - b * b * b, 1.5 / h * ob * ob * (1.0 + b), ob * ob * ob / (h * h))


class PeerController(Fmi2Slave):
    author = "Quadrotor FMU developers"
    description = "Benchmark peer: CGNFTSMC quadrotor controller in Python (PythonFMU)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.inp = [0.0] * len(INPUTS)
        self.out = [0.0] * len(OUTPUTS)
        self.fresh = False
        self.started = False
        self.td = [[0.0] * 4 for _ in range(6)]
        self.eso = [[0.0] * 3 for _ in range(6)]
        self.gain = [(0.0, 0.0, 0.0)] * 6  # the ESO gain, set at the first step (as quadcore)
        self.gain_h = None
        self.target = [0.0] * 6
        self.applied = [0.0] * 6
        for i, name in enumerate(INPUTS):
            self.register_variable(Real(name, causality=Fmi2Causality.input,
                                        getter=lambda i=i: self.inp[i],
                                        setter=lambda v, i=i: self._set(i, v)))
        for i, name in enumerate(OUTPUTS):
            self.register_variable(Real(name, causality=Fmi2Causality.output,
                                        getter=lambda i=i: self._outputs()[i]))

    def _set(self, i, v):
        self.inp[i] = v
        self.fresh = False

    def _outputs(self):
        if not self.fresh:
            self._compute()
        return self.out

    def _start(self):
        y = self.inp[4:10]
        self.td = [[y[i], 0.0, 0.0, 0.0] for i in range(6)]
        self.eso = [[y[i], 0.0, 0.0] for i in range(6)]
        self.started = True

    def _law(self, i, y, est):
        r1, r2, h0, w, b0, alpha, beta, mn, pq, k1, k2, delta = CHANNELS[i]
        td = self.td[i]
        e = td[0] - y
        e_dot = td[1] - est[1]
        s = e + alpha * sig(e, mn) + beta * sig(e_dot, pq)
        reach = k1 * s + k2 * min(max(s / delta, -1.0), 1.0)
        equiv = (1.0 / (beta * pq)) * sig(e_dot, 2.0 - pq) * (1.0 + alpha * mn * math.pow(abs(e), mn - 1.0))
        return (td[3] - est[2] + reach + equiv) / b0, s

    def _compute(self):
        inp, out = self.inp, self.out
        if not self.started:
            self._start()
        y = inp[4:10]
        est = []
        for i in range(6):
            z, l = self.eso[i], self.gain[i]
            eps = y[i] - z[0]
            est.append((z[0] + l[0] * eps, z[1] + l[1] * eps, z[2] + l[2] * eps))
        u = [0.0, 0.0, 0.0]
        for i in range(3):
            u[i], out[28 + i] = self._law(i, y[i], est[i])
        u[2] += MASS * G
        # limits, then the exact inversion at the yaw TD's value
        uz = min(max(u[2], THRUST_MIN), THRUST_MAX)
        h_max = min(uz * math.tan(TILT_MAX), math.sqrt(max(THRUST_MAX * THRUST_MAX - uz * uz, 0.0)))
        hh = math.hypot(u[0], u[1])
        k = h_max / hh if hh > h_max else 1.0
        ul = (u[0] * k, u[1] * k, uz)
        f = math.sqrt(ul[0] * ul[0] + ul[1] * ul[1] + ul[2] * ul[2])
        sp, cp = math.sin(self.td[5][0]), math.cos(self.td[5][0])
        theta_d = math.atan2(ul[0] * cp + ul[1] * sp, ul[2])
        phi_d = math.asin(min(max((ul[0] * sp - ul[1] * cp) / f, -1.0), 1.0))
        self.target = [inp[0], inp[1], inp[2], phi_d, theta_d, inp[3]]
        tau = [0.0, 0.0, 0.0]
        for i in range(3, 6):
            ui, out[28 + i] = self._law(i, y[i], est[i])
            tau[i - 3] = min(max(ui, -TORQUE_MAX), TORQUE_MAX)
        # mixer (rotor-speed outputs)
        a = f / (4.0 * C_T)
        x, yy, z = tau[0] / (4.0 * ARM), tau[1] / (4.0 * ARM), tau[2] / (4.0 * C_M)
        w2 = (a - x - yy + z, a - x + yy - z, a + x + yy + z, a + x - yy - z)
        # the force the thrust realises at the measured attitude, fed to the position ESOs
        sf, cf = math.sin(y[3]), math.cos(y[3])
        st, ct = math.sin(y[4]), math.cos(y[4])
        ss, cs = math.sin(y[5]), math.cos(y[5])
        self.applied = [(cf * st * cs + sf * ss) * f, (cf * st * ss - sf * cs) * f,
                        cf * ct * f - MASS * G, tau[0], tau[1], tau[2]]
        out[0], out[1], out[2], out[3] = f, tau[0], tau[1], tau[2]
        for j in range(4):
            out[4 + j] = min(math.sqrt(max(w2[j], 0.0)), OMEGA_MAX)
        out[8], out[9] = phi_d, theta_d
        for i in range(6):
            out[10 + 3 * i], out[11 + 3 * i], out[12 + 3 * i] = est[i]
        out[34], out[35], out[36] = u
        self.fresh = True

    def do_step(self, current_time, step_size):
        h = step_size
        if not self.fresh:
            self._compute()
        if self.gain_h != h:
            self.gain = [zoh_gain(c[3], h) for c in CHANNELS]
            self.gain_h = h
        y = self.inp[4:10]
        for i in range(6):
            r1, r2, h0, _, b0 = CHANNELS[i][:5]
            h0 = max(h0, h)
            v1, v2, v3, v4 = self.td[i]
            self.td[i] = [v1 + h * v2, v2 + h * fhan(v1 - self.target[i], v2, r1, h0),
                          v3 + h * v4, v4 + h * fhan(v3 - v2, v4, r2, h0)]
            z1, z2, z3 = self.eso[i]
            l = self.gain[i]
            eps = y[i] - z1
            c0, c1, c2 = z1 + l[0] * eps, z2 + l[1] * eps, z3 + l[2] * eps
            hh = 0.5 * h * h
            u = self.applied[i]
            self.eso[i] = [c0 + h * c1 + hh * c2 + b0 * hh * u, c1 + h * c2 + b0 * h * u, c2]
        return True  # outputs hold this step's command (zero-order hold, as the Rust FMU)
