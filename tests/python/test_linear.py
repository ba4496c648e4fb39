"""`fmu-build linearize` writes the linear model of RPSystem at its 30 Hz synchronous steady state
as an .npz; python-control loads it as it is, and its response to a small step of slider.F_ext
matches the FMU's own small-signal response (FMPy, the same step on one of two otherwise equal
runs, their difference)."""

from __future__ import annotations

import numpy as np
import pytest

from cosim_engines import fmu_build
from rp_helpers import simulate

T_STEP = 0.4  # s: the start-up transient of the drive has died out (hunting decays in < 0.1 s)
T_END = 0.55
DT = 1e-4
FORCE = 0.2  # N, against about 1.5 N of friction at 75 mm/s
OUTPUTS = ("motor.speed", "slider.v", "slider.x", "arm.w_tip", "motor.torque")


@pytest.fixture(scope="module")
def linear_model(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("linear") / "RPSystem_30Hz.npz"
    fmu_build("linearize", fmu_path("RPSystem"), "--out", out)
    with np.load(out) as z:
        return {k: z[k] for k in z.files}


def test_npz_loads_in_python_control(linear_model):
    import control as ct

    m = linear_model
    sys = ct.ss(m["A"], m["B"], m["C"], m["D"])
    assert sys.nstates == len(m["states"]) == 12
    # Every input of the model, also those the direct supply leaves unused (their columns are 0).
    assert list(m["inputs"]) == ["supply.u_a", "supply.u_b", "supply.u_c", "slider.F_ext",
                                 "servo.x_ref", "servo.speed_ref", "servo.i_q_ref",
                                 "motor.T_load", "arm.F_tip", "servo.i_q_ff"]
    # The load torque decelerates the rotor: -1 / (J_m + J_b) in the speed's row.
    speed = list(m["states"]).index("motor.speed")
    assert abs(m["B"][speed, 7] * (0.67e-4 + 1.56e-5) + 1) < 1e-9
    assert "motor.i_a" not in list(m["outputs"])  # periodic in the synchronous frame
    # The operating point: synchronous speed 2 pi 30 / 4 rad/s, load angle -79.27 deg.
    states = list(m["states"])
    assert abs(m["x0"][states.index("motor.speed")] - 2 * np.pi * 30 / 4) < 1e-9
    assert abs(np.degrees(m["x0"][states.index("motor.delta")]) + 79.27) < 0.01
    poles = sys.poles()
    assert np.all(poles.real < 0)
    # The hunting mode of physics.md's table: 28.55 Hz, zeta 0.553.
    hunting = min(poles, key=lambda p: abs(p - (-0.553 * 34.25 * 2 * np.pi + 28.55j * 2 * np.pi)))
    assert abs(hunting.imag / (2 * np.pi) - 28.55) < 0.06
    assert abs(-hunting.real / abs(hunting) - 0.553) < 0.011


def test_step_response_matches_the_fmu(linear_model, fmu_path):
    import control as ct

    m = linear_model
    outputs = list(m["outputs"])
    k_in = list(m["inputs"]).index("slider.F_ext")
    rows = [outputs.index(n) for n in OUTPUTS]
    sys = ct.ss(m["A"], m["B"][:, [k_in]], m["C"][rows, :], m["D"][rows][:, [k_in]])
    t_lin = np.arange(0.0, T_END - T_STEP + DT / 2, DT)
    lin = ct.forced_response(sys, T=t_lin, U=np.full_like(t_lin, FORCE)).outputs

    path = fmu_path("RPSystem")
    common = dict(start_time=0.0, stop_time=T_END, output_interval=DT, relative_tolerance=1e-10,
                  output=list(OUTPUTS))
    # The phase voltages are inputs too (used in the external supply mode only): zero.
    names = ("time", "supply.u_a", "supply.u_b", "supply.u_c", "slider.F_ext")
    signal = np.array([(0.0, 0, 0, 0, 0.0), (T_STEP, 0, 0, 0, 0.0), (T_STEP, 0, 0, 0, FORCE),
                       (T_END, 0, 0, 0, FORCE)], dtype=[(n, np.float64) for n in names])
    base = simulate(path, **common)
    step = simulate(path, input=signal, **common)
    after = base["time"] >= T_STEP - 1e-9
    assert np.allclose(base["time"][after] - T_STEP, t_lin[: after.sum()], atol=1e-9)
    for k, name in enumerate(OUTPUTS):
        fmu = (step[name] - base[name])[after]
        ours = lin[k][: len(fmu)]
        scale = np.max(np.abs(ours))
        err = np.max(np.abs(fmu - ours)) / scale
        print(f"{name}: peak {scale:.4g}, largest difference {err:.2e} of it")
        assert scale > 0
        assert err < 0.01, f"{name}: the FMU's small-signal response differs by {err:.2%}"
