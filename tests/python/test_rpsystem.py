"""RPSystem co-simulated by FMPy: direct-on-line starts at 30, 40 and 50 Hz.

Reference numbers (shared/reference/physics.md): synchronous speed 2 pi f / p rad/s with p = 4,
slider speed (f / p) * lead with lead = 10 mm, the speed overshoots and dips below synchronous
before it settles (overshoot about 4 / 18 / 29 %, within 2 % after about 35 / 38 / 71 ms, phase
current peaks about 6.5 / 7.9 / 9.4 A), the tip rings at the first bending
mode (18.6 Hz), and the peak tip deflection is about 0.80 / 1.22 / 1.66 mm.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rp_helpers import result_of, start_simulation, window, zero_crossing_frequency, fft_peak_frequency

P = 4
LEAD = 0.010
FREQS = (30.0, 40.0, 50.0)
PEAK_TIP = {30.0: 0.80e-3, 40.0: 1.22e-3, 50.0: 1.66e-3}
OVERSHOOT = {30.0: 0.04, 40.0: 0.18, 50.0: 0.29}
SETTLE_2PCT = {30.0: 0.035, 40.0: 0.038, 50.0: 0.071}
PEAK_CURRENT = {30.0: 6.5, 40.0: 7.9, 50.0: 9.4}
F1 = 18.6
OUTPUTS = ["motor.speed", "slider.v", "slider.x", "motor.theta", "arm.w_tip", "motor.i_a", "motor.i_b", "motor.i_c"]


def sync_speed(f: float) -> float:
    return 2 * math.pi * f / P


@pytest.fixture(scope="module")
def runs(fmu_path):
    """The three simulations, started together in child processes."""
    path = fmu_path("RPSystem")
    futures = {
        f: start_simulation(
            path,
            fmi_type="CoSimulation",
            start_time=0.0,
            stop_time=1.0,
            output_interval=1e-4,
            start_values={"supply.f": f},
            output=OUTPUTS,
        )
        for f in FREQS
    }
    return {f: result_of(fut, f"RPSystem at {f} Hz") for f, fut in futures.items()}


@pytest.mark.parametrize("f", FREQS)
def test_result_covers_the_run(runs, f):
    r = runs[f]
    t = r["time"]
    assert t[0] == pytest.approx(0.0, abs=1e-12)
    assert t[-1] == pytest.approx(1.0, abs=1e-9)
    assert len(t) == pytest.approx(10001, abs=1)
    for name in OUTPUTS:
        assert np.all(np.isfinite(r[name])), name


@pytest.mark.parametrize("f", FREQS)
def test_mean_speed_is_synchronous(runs, f):
    _, w = window(runs[f], "motor.speed", 0.3, 1.0)
    ws = sync_speed(f)
    mean = float(np.mean(w))
    print(f"{f} Hz: mean motor.speed {mean:.5f} rad/s ({mean * 30 / math.pi:.3f} r/min), expected {ws:.5f}")
    assert mean == pytest.approx(ws, rel=0.005)


@pytest.mark.parametrize("f", FREQS)
def test_mean_slider_speed(runs, f):
    _, v = window(runs[f], "slider.v", 0.3, 1.0)
    expected = f / P * LEAD
    mean = float(np.mean(v))
    print(f"{f} Hz: mean slider.v {mean * 1e3:.4f} mm/s, expected {expected * 1e3:.4f}")
    assert mean == pytest.approx(expected, rel=0.01)


@pytest.mark.parametrize("f", FREQS)
def test_slider_follows_the_screw(runs, f):
    """The slider position stays at theta lead / (2 pi): the screw spring barely deflects."""
    r = runs[f]
    x_screw = r["motor.theta"] * LEAD / (2 * math.pi)
    err = np.max(np.abs(r["slider.x"] - x_screw))
    assert err < 2e-5, f"max |slider.x - theta lead / 2 pi| = {err:.3g} m"
    # and it travelled v t after the start
    expected_x = f / P * LEAD * 1.0
    assert r["slider.x"][-1] == pytest.approx(expected_x, rel=0.05)


@pytest.mark.parametrize("f", FREQS)
def test_speed_overshoots_then_dips_then_settles(runs, f):
    t, w = window(runs[f], "motor.speed", 0.0, 1.0)
    ws = sync_speed(f)
    k = int(np.argmax(w))
    overshoot = w[k] / ws - 1
    after = w[k:][t[k:] <= 0.3]
    undershoot = 1 - float(np.min(after)) / ws
    late = np.abs(w[t >= 0.15] / ws - 1)
    print(
        f"{f} Hz: peak {w[k]:.3f} rad/s at {t[k] * 1e3:.1f} ms (overshoot {overshoot * 100:.1f} %), "
        f"then down to {np.min(after):.3f} (dip {undershoot * 100:.1f} % below), "
        f"max deviation after 0.15 s {np.max(late) * 100:.3f} %"
    )
    assert t[k] < 0.3, "the speed peak comes after the start transient"
    assert overshoot > 0.01, f"no overshoot above synchronous speed ({overshoot * 100:.2f} %)"
    assert undershoot > 0.002, f"no dip below synchronous speed after the peak ({undershoot * 100:.2f} %)"
    assert np.max(late) < 0.02, "the speed has not settled within 2 % after 0.15 s"
    assert overshoot == pytest.approx(OVERSHOOT[f], abs=0.02), "overshoot differs from the reference"


@pytest.mark.parametrize("f", FREQS)
def test_settling_time(runs, f):
    t, w = window(runs[f], "motor.speed", 0.0, 1.0)
    outside = np.nonzero(np.abs(w / sync_speed(f) - 1) > 0.02)[0]
    assert len(outside) > 0
    t_settle = float(t[outside[-1] + 1])
    print(f"{f} Hz: within 2 % of synchronous speed from {t_settle * 1e3:.1f} ms (reference {SETTLE_2PCT[f] * 1e3:.0f} ms)")
    assert t_settle == pytest.approx(SETTLE_2PCT[f], rel=0.15)


@pytest.mark.parametrize("f", FREQS)
def test_peak_phase_current(runs, f):
    r = runs[f]
    currents = np.vstack([r["motor.i_a"], r["motor.i_b"], r["motor.i_c"]])
    peak = float(np.max(np.abs(currents)))
    print(f"{f} Hz: peak phase current {peak:.2f} A (reference {PEAK_CURRENT[f]} A)")
    assert peak == pytest.approx(PEAK_CURRENT[f], rel=0.10)
    # Star connection with isolated neutral: the phase currents sum to zero.
    assert np.max(np.abs(currents.sum(axis=0))) < 1e-6 * peak


@pytest.mark.parametrize("f", FREQS)
def test_tip_rings_at_first_mode(runs, f):
    t, w = window(runs[f], "arm.w_tip", 0.3, 1.0)
    fz = zero_crossing_frequency(t, w)
    ff = fft_peak_frequency(t, w)
    print(f"{f} Hz: tip vibration {fz:.3f} Hz (zero crossings), {ff:.3f} Hz (FFT peak)")
    assert fz == pytest.approx(F1, abs=0.3)
    assert ff == pytest.approx(F1, abs=0.3)


def test_peak_tip_deflection_grows_with_speed(runs):
    peaks = {f: float(np.max(np.abs(runs[f]["arm.w_tip"]))) for f in FREQS}
    print("peak |arm.w_tip|: " + ", ".join(f"{f:g} Hz {p * 1e3:.3f} mm" for f, p in peaks.items()))
    assert peaks[30.0] < peaks[40.0] < peaks[50.0]
    for f in FREQS:
        assert peaks[f] == pytest.approx(PEAK_TIP[f], rel=0.10), f"{f} Hz"
