"""Model exchange and the optional capabilities through FMPy.

FMPy integrates the model-exchange interface with CVODE and must match the co-simulation
result within 1e-5 relative on motor speed and 1e-3 of the peak tip deflection (issue 6);
the FMU state and directional-derivative capabilities are used through FMPy's own wrappers.
"""

from __future__ import annotations

import numpy as np

from rp_helpers import result_of, start_simulation


def test_cvode_on_model_exchange_matches_co_simulation(fmu_path):
    path = fmu_path("RPSystem")
    out = ["motor.speed", "arm.w_tip", "slider.v"]
    common = dict(stop_time=1.0, output_interval=1e-3, start_values={"supply.f": 50.0}, output=out)
    cs = start_simulation(path, fmi_type="CoSimulation", relative_tolerance=1e-9, **common)
    me = start_simulation(path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-9, **common)
    cs, me = result_of(cs, "co-simulation"), result_of(me, "model exchange (CVode)")
    assert len(cs) == len(me)
    np.testing.assert_allclose(me["time"], cs["time"], atol=1e-9)
    speed_err = np.max(np.abs(me["motor.speed"] - cs["motor.speed"])) / np.max(np.abs(cs["motor.speed"]))
    peak_cs, peak_me = np.max(np.abs(cs["arm.w_tip"])), np.max(np.abs(me["arm.w_tip"]))
    print(f"ME vs CS: speed {speed_err:.2e} of its peak, peak tip {peak_me:.6e} vs {peak_cs:.6e}")
    assert speed_err < 1e-5
    assert abs(peak_me - peak_cs) < 1e-3 * peak_cs
    # Settles to 750 r/min in both.
    assert abs(me["motor.speed"][-1] - 2 * np.pi * 50 / 4) < 0.005 * 2 * np.pi * 50 / 4


def _fmu_state_roundtrip(path: str) -> tuple[list[float], list[float], list[float]]:
    """In a child process: run to 0.4 s, save (get + serialize), run on, restore from the
    deserialized bytes, run on again; also a directional derivative."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="s")
    fmu.instantiate()
    fmu.setupExperiment(tolerance=1e-6, startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    h = 1e-3
    for k in range(400):
        fmu.doStep(k * h, h)
    state = fmu.getFMUState()
    blob = fmu.serializeFMUState(state)
    fmu.freeFMUState(state)
    first = []
    for k in range(400, 600):
        fmu.doStep(k * h, h)
        first.append(fmu.getReal([vr["motor.speed"], vr["arm.w_tip"]]))
    restored = fmu.deSerializeFMUstate(blob)
    fmu.setFMUState(restored)
    fmu.freeFMUState(restored)
    again = []
    for k in range(400, 600):
        fmu.doStep(k * h, h)
        again.append(fmu.getReal([vr["motor.speed"], vr["arm.w_tip"]]))
    d = fmu.getDirectionalDerivative([vr["slider.a"]], [vr["slider.F_ext"]], [1.0])
    fmu.terminate()
    fmu.freeInstance()
    return first, again, d


def test_fmu_state_and_directional_derivative_through_fmpy(fmu_path):
    import concurrent.futures
    import multiprocessing

    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=ctx) as pool:
        first, again, d = pool.submit(_fmu_state_roundtrip, str(fmu_path("RPSystem"))).result(timeout=300)
    assert first == again, "restoring the serialized state must reproduce the run bit for bit"
    # d slider.a / d F_ext = 1 / (m_s + m_a - sum Gamma_i^2) = 1 / (1.5 + 0.019029...)
    assert abs(d[0] - 1.0 / 1.519029) < 1e-5, d
