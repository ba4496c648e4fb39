"""Friction and end stops as FMI events (issue 28), through FMPy.

Model exchange lets CVode locate the state events from the event indicators and runs FMPy's
event iteration; co-simulation locates them inside its steps. Both must agree within 0.5 % of
the peak on the direct start into an end stop and on a servo reversal with friction; FMI 3.0
co-simulation with event mode and early return must stop at the events and give the same
run.
"""

from __future__ import annotations

import numpy as np

import concurrent.futures
import multiprocessing

from rp_helpers import SIM_TIMEOUT, result_of, start_simulation

FRICTION = {"slider.F_s": 25.0, "slider.F_c": 15.0, "slider.v_s": 0.005}
STOP = {"slider.stops": True, "slider.x_max": 0.02}


def _on_grid(result: np.ndarray, names: list[str], t: np.ndarray) -> dict[str, np.ndarray]:
    """The columns `names` of `result` at the times `t` (model exchange records the events'
    instants too: the value after the event, the last of equal times, is taken)."""
    time = result["time"]
    keep = np.append(time[1:] != time[:-1], True)
    return {n: np.interp(t, time[keep], result[n][keep]) for n in names}


def _switches(result: np.ndarray) -> tuple[int, int]:
    """(changes of slider.stuck, contacts begun) seen in the recorded rows."""
    stuck = result["slider.stuck"].astype(float)
    touching = (result["slider.F_stop"] != 0.0).astype(float)
    return int(np.sum(np.abs(np.diff(stuck)))), int(np.sum(np.diff(touching) > 0))


def _compare(cs: np.ndarray, me: np.ndarray, names: list[str], what: str) -> None:
    """`me` against `cs` on `cs`'s rows: each column within 0.5 % of its peak."""
    t = cs["time"]
    on_grid = _on_grid(me, names, t)
    for n in names:
        scale = np.max(np.abs(cs[n]))
        err = np.max(np.abs(on_grid[n] - cs[n]))
        print(f"{what}: {n} differs by {err:.3e}, peak {scale:.3e} ({err / scale * 100:.3f} %)")
        assert err < 5e-3 * scale, f"{what}: {n} differs by {err / scale * 100:.3f} % of its peak"


def test_model_exchange_with_cvode_locates_the_stop_as_co_simulation_does(fmu_path):
    path = fmu_path("RPSystem")
    out = ["slider.x", "slider.v", "arm.w_tip", "slider.F_stop", "slider.stuck"]
    common = dict(stop_time=0.6, output_interval=1e-4, start_values={**STOP, **FRICTION}, output=out)
    cs = start_simulation(path, fmi_type="CoSimulation", **common)
    me = start_simulation(path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-8, **common)
    cs, me = result_of(cs, "co-simulation"), result_of(me, "model exchange (CVode)")
    _compare(cs, me, ["slider.x", "arm.w_tip", "slider.F_stop"], "start into the stop")
    # The contact: slider.x crossing x_max, interpolated on each run's own rows.
    for res, what in ((cs, "CS"), (me, "ME")):
        x, t = res["slider.x"], res["time"]
        k = int(np.argmax(x >= 0.02))
        contact = t[k - 1] + (t[k] - t[k - 1]) * (0.02 - x[k - 1]) / (x[k] - x[k - 1])
        stuck, contacts = _switches(res)
        print(f"{what}: contact at {contact:.6f} s; {stuck} friction switches, {contacts} contacts in the rows")
        assert abs(contact - 0.274) < 0.002, f"{what}: contact at {contact}"
        assert stuck >= 1 and contacts >= 1


def _cs_with_slopes(path: str, start: dict, stop: float, h: float, amplitude: float, w: float,
                    out: list[str]) -> np.ndarray:
    """In a child process: FMI 2.0 co-simulation of `path` with servo.x_ref = A (1 - cos w t)
    set at each communication point with its slope to the next one (fmi2SetRealInputDerivatives),
    so that the FMU follows the same linear segments as model exchange's interpolated input
    (FMPy's own set_input_derivatives needs exactly nine inputs in 0.3.32)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(path)
    var = {v.name: v for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="slopes")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0, stopTime=stop)
    for name, value in start.items():
        v = var[name]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [float(value)])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            fmu.setInteger([v.valueReference], [int(value)])
    x_ref = var["servo.x_ref"].valueReference
    reals = [var[n].valueReference for n in out if var[n].type == "Real"]
    bools = [var[n].valueReference for n in out if var[n].type == "Boolean"]
    command = lambda t: amplitude * (1.0 - np.cos(w * t))  # noqa: E731
    fmu.setReal([x_ref], [command(0.0)])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    rows = []
    n = int(round(stop / h))
    for k in range(n):
        t = k * h
        fmu.setReal([x_ref], [command(t)])
        fmu.setRealInputDerivatives([x_ref], [1], [(command(t + h) - command(t)) / h])
        fmu.doStep(t, h)
        row = dict(zip([n_ for n_ in out if var[n_].type == "Real"], fmu.getReal(reals)))
        row.update(zip([n_ for n_ in out if var[n_].type == "Boolean"], fmu.getBoolean(bools)))
        rows.append((t + h, *[row[n_] for n_ in out]))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows, dtype=[("time", np.float64)] + [(n_, np.float64) for n_ in out])


def test_model_exchange_with_cvode_follows_the_reversal_as_co_simulation_does(fmu_path):
    # The servo out 10 mm and back (x_ref = A (1 - cos 4 pi t), turning at 0.25 s) against
    # physics.md's friction: the slider sticks and slips where it moves slowly, at the start and
    # at the turn. Co-simulation follows the input table's segments (input derivatives), as
    # model exchange does: a held input alone moves the stick-slip's timing, and with it the
    # tip, by about 1 % of its peak.
    path = fmu_path("RPSystem")
    amplitude, w, stop = 0.005, 4 * np.pi, 0.33
    t = np.linspace(0.0, stop, 331)
    signal = np.zeros(len(t), dtype=[("time", np.float64), ("servo.x_ref", np.float64)])
    signal["time"] = t
    signal["servo.x_ref"] = amplitude * (1.0 - np.cos(w * t))
    out = ["slider.x", "servo.error", "arm.w_tip", "slider.stuck", "slider.F_fr", "slider.F_stop"]
    start = {"supply.mode": 5, "servo.profile": 1, **FRICTION}
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=ctx) as pool:
        cs = pool.submit(_cs_with_slopes, path, start, stop, 1e-3, amplitude, w, out)
        # CVode restarts at every switch of the stick-slip: output points 0.1 ms apart keep its
        # steps per output interval under its limit (500). The table's points are 1 ms apart,
        # the co-simulation's communication points too.
        me = start_simulation(path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-7,
                              stop_time=stop, output_interval=1e-4, start_values=start, input=signal,
                              output=out)
        cs = cs.result(timeout=SIM_TIMEOUT)
    me = result_of(me, "model exchange (CVode)")
    _compare(cs, me, ["slider.x", "servo.error", "arm.w_tip"], "reversal")
    for res, what in ((cs, "CS"), (me, "ME")):
        stuck, _ = _switches(res)
        print(f"{what}: {stuck} friction switches in the rows")
        # Held at the start, away, stick-slip at the start and at the turn.
        assert stuck >= 5, f"{what}: {stuck} switches"


def test_fmi3_co_simulation_returns_early_at_the_events(fmu_dir):
    path = str(fmu_dir / "fmi3" / "RPSystem.fmu")
    out = ["slider.x", "arm.w_tip", "slider.F_stop", "slider.stuck"]
    common = dict(stop_time=0.3, output_interval=1e-3, start_values={**STOP, **FRICTION}, output=out)
    plain = start_simulation(path, **common)
    early = start_simulation(path, use_event_mode=True, early_return_allowed=True, **common)
    plain, early = result_of(plain, "FMI 3.0 co-simulation"), result_of(early, "with early return")
    t = early["time"]
    off_grid = t[np.abs(t / 1e-3 - np.round(t / 1e-3)) > 1e-6]
    print(f"early returns at {off_grid}")
    # The breakaway (1.608 ms) and the contact (0.27407 s with the friction) are communication
    # points, each recorded before and after its event mode.
    assert np.any(np.abs(off_grid - 1.6077e-3) < 1e-6), off_grid
    assert np.any(np.abs(off_grid - 0.274067) < 1e-5), off_grid
    assert len(off_grid) == 2 * len(np.unique(off_grid)), off_grid
    _compare(plain, early, ["slider.x", "arm.w_tip"], "FMI 3.0 early return")
