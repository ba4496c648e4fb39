"""RPDrive and FlexibleArm simulated alone by FMPy.

FlexibleArm reference numbers (shared/reference/physics.md): EI = 6.731 N m^2, rho A = 0.406 kg/m,
m_a = 0.1421 kg, first mode 18.600 Hz, static tip deflection per 1 m/s^2 of base acceleration
rho A L^4 / (8 EI) = 0.1131 mm (the tip lags: -0.1131 mm), and after a velocity step v of the base
the tip peaks at about 1.04 mm for v = 75 mm/s (all modes).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rp_helpers import result_of, simulate, start_simulation, window, zero_crossing_frequency

P = 4
LEAD = 0.010


def input_signal(name: str, value: float, t_end: float = 1.0) -> np.ndarray:
    return np.array([(0.0, value), (t_end, value)], dtype=[("time", np.float64), (name, np.float64)])


# ---------------------------------------------------------------------------------------- RPDrive

DRIVE_FREQS = (30.0, 50.0)


@pytest.fixture(scope="module")
def drive_runs(fmu_path):
    path = fmu_path("RPDrive")
    futures = {
        f: start_simulation(
            path,
            fmi_type="CoSimulation",
            stop_time=1.0,
            output_interval=1e-4,
            start_values={"supply.f": f},
            input=input_signal("slider.F_arm", 0.0),
            output=["motor.speed", "motor.theta", "slider.x", "slider.v", "slider.a", "motor.i_a"],
        )
        for f in DRIVE_FREQS
    }
    return {f: result_of(fut, f"RPDrive at {f} Hz") for f, fut in futures.items()}


@pytest.mark.parametrize("f", DRIVE_FREQS)
def test_drive_alone_runs_at_synchronous_speed(drive_runs, f):
    r = drive_runs[f]
    assert r["time"][-1] == pytest.approx(1.0, abs=1e-9)
    _, w = window(r, "motor.speed", 0.3, 1.0)
    _, v = window(r, "slider.v", 0.3, 1.0)
    _, a = window(r, "slider.a", 0.3, 1.0)
    ws = 2 * math.pi * f / P
    print(f"RPDrive {f} Hz: mean speed {np.mean(w):.5f} rad/s (expected {ws:.5f}), "
          f"mean slider.v {np.mean(v) * 1e3:.4f} mm/s, mean slider.a {np.mean(a):.3g} m/s2")
    assert float(np.mean(w)) == pytest.approx(ws, rel=0.005)
    assert float(np.mean(v)) == pytest.approx(f / P * LEAD, rel=0.01)
    assert abs(float(np.mean(a))) < 0.01
    # The start overshoots (no arm, so a little more than RPSystem at most) and then settles.
    assert np.max(r["motor.speed"]) > 1.01 * ws
    assert np.max(np.abs(w / ws - 1)) < 0.02


@pytest.mark.parametrize("f", DRIVE_FREQS)
def test_drive_currents_are_sane(drive_runs, f):
    """A direct start draws a few amperes, not hundreds: reference peaks 6.5 A (30 Hz), 9.4 A (50 Hz)."""
    i = drive_runs[f]["motor.i_a"]
    peak = float(np.max(np.abs(i)))
    print(f"RPDrive {f} Hz: peak |motor.i_a| {peak:.2f} A")
    assert 1.0 < peak < 30.0


def test_drive_slider_follows_the_screw(drive_runs):
    r = drive_runs[30.0]
    x_screw = r["motor.theta"] * LEAD / (2 * math.pi)
    assert np.max(np.abs(r["slider.x"] - x_screw)) < 2e-5


def test_drive_torque_balance_under_load(fmu_path):
    """A constant 50 N pushing against the travel: the synchronous motor keeps its speed."""
    r = simulate(
        fmu_path("RPDrive"),
        fmi_type="CoSimulation",
        stop_time=0.6,
        output_interval=1e-4,
        start_values={"supply.f": 30.0},
        input=input_signal("slider.F_arm", -50.0, 0.6),
        output=["motor.speed", "motor.torque", "slider.v"],
    )
    _, w = window(r, "motor.speed", 0.3, 0.6)
    _, tq = window(r, "motor.torque", 0.3, 0.6)
    assert float(np.mean(w)) == pytest.approx(2 * math.pi * 30 / P, rel=0.005)
    # Torque balance at constant speed: T_e = R_b w + (F + R_f v) lead / (2 pi), R_b = 1e-4, R_f = 20.
    v = 30 / P * LEAD
    expected = 1e-4 * 2 * math.pi * 30 / P + (50.0 + 20.0 * v) * LEAD / (2 * math.pi)
    print(f"RPDrive, 50 N load: mean torque {np.mean(tq):.5f} N m, expected {expected:.5f}")
    assert float(np.mean(tq)) == pytest.approx(expected, rel=0.03)


# ------------------------------------------------------------------------------------ FlexibleArm

ARM_PARAMS = ["arm.m", "arm.m_residual", "arm.f[1]", "arm.f[2]", "arm.f[3]"]


@pytest.fixture(scope="module")
def arm_static(fmu_path):
    """Constant base acceleration 1 m/s^2 from t = 0, damping 0.2 so it settles within 1 s."""
    return simulate(
        fmu_path("FlexibleArm"),
        fmi_type="CoSimulation",
        stop_time=1.0,
        output_interval=1e-4,
        start_values={"arm.zeta": 0.2},
        input=input_signal("base.a", 1.0),
        output=["arm.w_tip", "arm.F_base", "base.a"] + ARM_PARAMS,
    )


def test_arm_parameters(arm_static):
    r = arm_static
    print({k: float(r[k][-1]) for k in ARM_PARAMS})
    assert float(r["arm.m"][-1]) == pytest.approx(0.1421, rel=0.002)
    assert float(r["arm.f[1]"][-1]) == pytest.approx(18.600, abs=0.02)
    assert float(r["arm.f[2]"][-1]) == pytest.approx(116.56, rel=0.002)
    assert float(r["arm.f[3]"][-1]) == pytest.approx(326.37, rel=0.002)
    # Three modes hold 86.6 % of the mass; more modes hold more.
    m, m_res = float(r["arm.m"][-1]), float(r["arm.m_residual"][-1])
    assert 0.0 < m_res < 0.14 * m


def test_arm_quasi_static_tip_deflection(arm_static):
    r = arm_static
    assert np.all(r["base.a"] == pytest.approx(1.0))
    _, w = window(r, "arm.w_tip", 0.8, 1.0)
    mean = float(np.mean(w))
    print(f"FlexibleArm, base.a = 1 m/s2: tip {mean * 1e3:.5f} mm (expected -0.1131), "
          f"spread {np.ptp(w) * 1e3:.2e} mm")
    assert mean == pytest.approx(-0.1131e-3, rel=0.01)
    assert np.ptp(w) < 0.01 * 0.1131e-3, "not settled"


def test_arm_base_force_is_modal_mass_times_acceleration(arm_static):
    """Settled under a, the modes push on the base with -(m - m_residual) a."""
    r = arm_static
    _, fb = window(r, "arm.F_base", 0.8, 1.0)
    m_modal = float(r["arm.m"][-1] - r["arm.m_residual"][-1])
    print(f"FlexibleArm: F_base {np.mean(fb):.6f} N, modal mass {m_modal:.6f} kg")
    assert float(np.mean(fb)) == pytest.approx(-m_modal * 1.0, rel=0.01)


def test_arm_velocity_step(fmu_path):
    """Ideal start: the base jumps to 75 mm/s at t = 0 (base.v0); the tip swings back to about
    1.04 mm (all modes) and rings at 18.6 Hz, undamped enough to keep ringing."""
    r = simulate(
        fmu_path("FlexibleArm"),
        fmi_type="CoSimulation",
        stop_time=1.0,
        output_interval=1e-4,
        start_values={"base.v0": 0.075},
        input=input_signal("base.a", 0.0),
        output=["arm.w_tip"],
    )
    w = r["arm.w_tip"]
    peak = float(np.max(np.abs(w)))
    t, w_late = window(r, "arm.w_tip", 0.1, 1.0)
    fz = zero_crossing_frequency(t, w_late)
    print(f"FlexibleArm, velocity step 75 mm/s: peak {peak * 1e3:.4f} mm, ringing {fz:.3f} Hz")
    assert peak == pytest.approx(1.04e-3, rel=0.05)
    # The tip first lags behind the base: negative deflection.
    assert w[np.argmax(np.abs(w))] < 0
    assert fz == pytest.approx(18.6, abs=0.3)
