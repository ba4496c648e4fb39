"""The servo drive (supply.mode = servo, issue 15) through FMPy: a ZVD-shaped 100 mm move
integrated by CVODE on the model-exchange interface (the move's phase boundaries are time
events) against the co-simulation run, and the target reached within 10 um."""

from __future__ import annotations

import numpy as np

from rp_helpers import result_of, start_simulation


def test_servo_move_in_model_exchange_matches_co_simulation(fmu_path):
    path = fmu_path("RPSystem")
    out = ["slider.x", "servo.x_cmd", "servo.error", "arm.w_tip", "motor.i_q"]
    start = {"supply.mode": 5, "servo.profile": 2, "servo.shaper": 3}
    common = dict(stop_time=1.2, output_interval=1e-3, start_values=start, output=out)
    cs = start_simulation(path, fmi_type="CoSimulation", relative_tolerance=1e-8, **common)
    me = start_simulation(path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8, **common)
    cs, me = result_of(cs, "co-simulation"), result_of(me, "model exchange (CVode)")
    for r in (cs, me):
        assert abs(r["slider.x"][-1] - 0.1) < 10e-6
        assert abs(r["servo.error"][-1]) < 10e-6
        assert abs(r["servo.x_cmd"][-1] - 0.1) < 1e-12
    # FMPy adds a row at each time event: compare on the co-simulation's grid.
    assert len(me) > len(cs), "the time events were reported"
    tip_cs, tip_me = (np.max(np.abs(r["arm.w_tip"][r["time"] >= 0.7])) for r in (cs, me))
    x_err = np.max(np.abs(np.interp(cs["time"], me["time"], me["slider.x"]) - cs["slider.x"]))
    print(f"servo ME vs CS: position {x_err:.2e} m, residual tip {tip_me:.4e} vs {tip_cs:.4e} m")
    assert x_err < 1e-6
    assert abs(tip_me - tip_cs) < 0.02 * tip_cs
