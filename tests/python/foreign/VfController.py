"""A V/f soft-start controller: three phase voltages u_k = U cos(theta - phi_k)."""
import math
from pythonfmu import Fmi2Causality, Fmi2Variability, Fmi2Slave, Real


class VfController(Fmi2Slave):
    author = "rp-fmu tests"
    description = "V/f soft start: the frequency ramps to f over t_ramp, U = k_U psi_f 2 pi f(t)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.f = 30.0
        self.t_ramp = 0.1
        self.k_U = 1.2
        self.psi_f = 0.0589
        self.u_a = 0.0
        self.u_b = 0.0
        self.u_c = 0.0
        self.f_now = 0.0
        for name in ("f", "t_ramp", "k_U", "psi_f"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        for name in ("u_a", "u_b", "u_c", "f_now"):
            self.register_variable(Real(name, causality=Fmi2Causality.output))

    def _outputs(self, t):
        if t < self.t_ramp:
            f_now = self.f * t / self.t_ramp
            theta = math.pi * self.f * t * t / self.t_ramp
        else:
            f_now = self.f
            theta = 2.0 * math.pi * self.f * (t - 0.5 * self.t_ramp)
        u = self.k_U * self.psi_f * 2.0 * math.pi * f_now
        self.f_now = f_now
        self.u_a = u * math.cos(theta)
        self.u_b = u * math.cos(theta - 2.0 * math.pi / 3.0)
        self.u_c = u * math.cos(theta + 2.0 * math.pi / 3.0)

    def exit_initialization_mode(self):
        self._outputs(0.0)

    def do_step(self, current_time, step_size):
        self._outputs(current_time + step_size)
        return True
