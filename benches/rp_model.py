"""The RPSystem equations in plain Python: what a Python user would write instead of the FMU.

A faithful port of src/model/system.rs, pmsm.rs, screw.rs, supply.rs and arm.rs (physics in
../shared/reference/physics.md) for the coupled system with the direct-on-line supply:

- PMSM in phase variables, star winding with isolated neutral: two current states i_a, i_b
  (i_c = -i_a - i_b), di_k/dt = (u_k - u_N - R i_k - e_k) / L_s with u_N making the sum zero,
  e_k = -p w psi_f sin(p theta - phi_k), T_e = -p psi_f sum_k i_k sin(p theta - phi_k);
- screw twist delta = theta - 2 pi S / l as a state: (J_m + J_b) w' = T_e - R_b w - K_b delta,
  delta' = w - (2 pi / l) v;
- slider with the arm's modes eliminated: (m_s + m_a - sum Gamma_i^2) S'' =
  (2 pi / l) K_b delta - R_f v + F_ext + sum_i Gamma_i (2 zeta w_i q_i' + w_i^2 q_i);
- clamped-free Euler-Bernoulli arm, n modes: q_i'' = -2 zeta w_i q_i' - w_i^2 q_i - Gamma_i S''.

State order (12 states with 3 modes): i_a, i_b, delta, w, S, v, q_1..q_n, q_1'..q_n'.
Scalar floats and the math module: for 12 states that is several times faster than numpy
array arithmetic per call.
"""

import math

SIN_2PI_3 = 0.8660254037844386


def clamped_free_root(i):
    """The i-th root of cos x cosh x = -1, by bisection in ((i-1) pi, i pi)."""
    g = lambda x: math.cos(x) + 1.0 / math.cosh(x)  # noqa: E731
    lo, hi = (i - 1) * math.pi, i * math.pi
    g_lo = g(lo)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid <= lo or mid >= hi:
            break
        if (g(mid) > 0.0) == (g_lo > 0.0):
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


class RPSystem:
    """Parameters (the FMU's defaults) and the right-hand side."""

    def __init__(self, f=50.0, n_modes=3):
        # supply (direct start), motor, screw, slider, arm: src/model/params.rs defaults
        self.f = f
        self.k_u = 1.2
        self.p = 4
        self.R = 1.2
        self.L, self.M = 3.5e-3, -1.5e-3
        self.psi_f = 0.0589
        self.J_m, self.R_b = 0.67e-4, 1e-4
        self.lead, self.J_b, self.K_b = 0.010, 1.56e-5, 80.0
        self.m_s, self.R_f = 1.5, 20.0
        length, width, thickness, rho, E = 0.350, 0.050, 0.004, 2030.0, 25.24e9
        self.zeta = 0.01
        self.n = n_modes

        # modal analysis (src/model/arm.rs)
        area = width * thickness
        ei = E * width * thickness**3 / 12.0
        rho_a = rho * area
        mass = rho_a * length
        self.m_a = mass
        self.omega, self.gamma, self.phi_tip = [], [], []
        for i in range(n_modes):
            bl = clamped_free_root(i + 1)
            beta = bl / length
            sigma = (math.cosh(bl) + math.cos(bl)) / (math.sinh(bl) + math.sin(bl))
            one_minus_sigma = (math.sin(bl) - math.cos(bl) - math.exp(-bl)) / (
                math.sinh(bl) + math.sin(bl)
            )
            self.omega.append(beta * beta * math.sqrt(ei / rho_a))
            self.gamma.append(rho_a * 2.0 * sigma / beta / math.sqrt(mass))
            y = bl  # the shape at the tip, x = length
            hyper = 0.5 * (one_minus_sigma * math.exp(y) + (1.0 + sigma) * math.exp(-y))
            self.phi_tip.append((hyper - math.cos(y) + sigma * math.sin(y)) / math.sqrt(mass))

        # derived constants (src/model/system.rs, Model::new)
        self.L_s = self.L - self.M
        self.J = self.J_m + self.J_b
        self.ratio = 2.0 * math.pi / self.lead
        self.m_eff = self.m_s + mass - sum(g * g for g in self.gamma)
        self.nx = 6 + 2 * n_modes
        # the FMU's state nominals; absolute tolerance = rtol * nominal, as in the FMU
        self.nominals = [1.0, 1.0, 1e-3, 100.0, 0.1, 0.1] + [1e-4] * n_modes + [1e-2] * n_modes
        # per-mode constants of the modal force and the modal equations
        self.c_qd = [g * 2.0 * self.zeta * w for g, w in zip(self.gamma, self.omega)]
        self.c_q = [g * w * w for g, w in zip(self.gamma, self.omega)]
        self.d_qd = [-2.0 * self.zeta * w for w in self.omega]
        self.w2 = [w * w for w in self.omega]

    def initial_state(self):
        return [0.0] * self.nx

    def rhs(self, t, y):
        """dy/dt at (t, y); y is any sequence of floats, the result a list."""
        n = self.n
        i_a, i_b, twist, w, _s, v = y[0], y[1], y[2], y[3], y[4], y[5]
        q = y[6 : 6 + n]
        qd = y[6 + n : 6 + 2 * n]
        i_c = -i_a - i_b
        p = self.p
        psi = self.psi_f
        # rotor angle from the twist and the slider position; back EMF and torque
        th_e = (twist + y[4] * self.ratio) * p
        s, c = math.sin(th_e), math.cos(th_e)
        hs, hc = -0.5 * s, c * SIN_2PI_3
        s0, s1, s2 = s, hs - hc, hs + hc
        k = w * (-p * psi)
        e0, e1, e2 = k * s0, k * s1, k * s2
        # direct supply: u_k = U cos(2 pi f t - phi_k), U = k_u psi_f 2 pi f
        amplitude = self.k_u * psi * 2.0 * math.pi * self.f
        ph = 2.0 * math.pi * self.f * t
        sp, cp = math.sin(ph), math.cos(ph)
        u0 = amplitude * cp
        u1 = amplitude * (-0.5 * cp + sp * SIN_2PI_3)
        u2 = amplitude * (-0.5 * cp - sp * SIN_2PI_3)
        u_n = (u0 + u1 + u2 - e0 - e1 - e2) * (1.0 / 3.0)
        inv = 1.0 / self.L_s
        R = self.R
        di_a = (u0 - u_n - i_a * R - e0) * inv
        di_b = (u1 - u_n - i_b * R - e1) * inv
        t_e = (i_a * s0 + i_b * s1 + i_c * s2) * (-p * psi)
        dw = (t_e - w * self.R_b - twist * self.K_b) * (1.0 / self.J)
        dtwist = w - v * self.ratio
        force = twist * (self.ratio * self.K_b) - v * self.R_f
        for i in range(n):
            force += qd[i] * self.c_qd[i] + q[i] * self.c_q[i]
        a = force * (1.0 / self.m_eff)
        dqd = [qd[i] * self.d_qd[i] - q[i] * self.w2[i] - a * self.gamma[i] for i in range(n)]
        return [di_a, di_b, dtwist, dw, v, a] + list(qd) + dqd

    def speed(self, y):
        return y[3]

    def w_tip(self, y):
        return sum(y[6 + i] * self.phi_tip[i] for i in range(self.n))
