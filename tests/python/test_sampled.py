"""The sampled servo (servo.f_sample = 8 kHz, issue 29) through FMPy: in model exchange every
sample is a time event (nextEventTime), the discrete controller runs in event mode and CVODE
integrates the held voltage between; the run equals co-simulation, whose integrator lands on
every sample inside a communication step that is no multiple of the sample period, within
0.5 % of each signal's peak. FMI 2.0 and FMI 3.0."""

from __future__ import annotations

import numpy as np
import pytest

from rp_helpers import result_of, start_simulation

OUT = ["motor.i_q", "motor.speed", "slider.x", "inverter.u_a"]
START = {"supply.mode": 5, "servo.f_sample": 8000.0}


@pytest.mark.parametrize("standard", ["fmi2", "fmi3"])
def test_sampled_servo_model_exchange_matches_co_simulation(fmu_path, standard):
    path = fmu_path("RPSystem")
    if standard == "fmi3":
        path = path.replace("RPSystem.fmu", "fmi3/RPSystem.fmu")
    # 60 ms of the move's acceleration: the current at its peak, 480 samples.
    common = dict(stop_time=0.06, start_values=START, output=OUT, relative_tolerance=1e-8)
    # Steps of 50 us, 0.4 sample periods; model-exchange rows every 300 us (2.4 periods).
    cs = start_simulation(path, fmi_type="CoSimulation", output_interval=5e-5, **common)
    me = start_simulation(path, fmi_type="ModelExchange", solver="CVode", output_interval=3e-4, **common)
    cs, me = result_of(cs, "co-simulation"), result_of(me, "model exchange (CVode)")
    # FMPy adds rows at each time event: 480 samples in 60 ms.
    assert len(me) > 480, f"only {len(me)} rows: the samples were not time events"
    # Compare the continuous signals where both have a row (every 300 us and the samples on
    # the co-simulation grid).
    t = me["time"]
    j = np.clip(np.round(t / 5e-5).astype(int), 0, len(cs) - 1)
    common_rows = np.abs(cs["time"][j] - t) < 1e-9
    assert common_rows.sum() > 200
    worst = {}
    for name in ("motor.i_q", "motor.speed", "slider.x"):
        peak = np.max(np.abs(cs[name]))
        dev = np.max(np.abs(cs[name][j[common_rows]] - me[name][common_rows]))
        worst[name] = dev / peak
    # Rows strictly between two samples (at a sample FMPy records the values before and after
    # the event at the same time).
    inside = np.abs(t * 8000 - np.round(t * 8000)) > 1e-3
    print(f"{standard} sampled servo ME vs CS, deviation / peak: {worst}")
    for name, rel in worst.items():
        assert rel < 5e-3, f"{name}: {rel:.2e} of peak"
    # The held voltage: between two samples the model-exchange rows of one period agree.
    k = np.floor(t * 8000 + 1e-6)
    u = me["inverter.u_a"]
    for j in range(1, len(t)):
        if k[j] == k[j - 1] and inside[j] and inside[j - 1]:
            assert u[j] == u[j - 1], f"inverter.u_a moved between samples at t = {t[j]}"
