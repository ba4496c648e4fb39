"""The FMI 3.0 FMUs in FMPy 0.3.32: validation, and simulation against the FMI 2.0 FMUs built
from the same core (co-simulation with and without Event Mode and early return, model
exchange with CVode). The FMI 3.0 FMUs are in RP_FMU_DIR/fmi3."""

from __future__ import annotations

import numpy as np
import pytest

from rp_helpers import MODELS

# Start values that make every model move: the lone arm gets a base velocity step, the robot
# starts both axes.
START = {"RPDrive": {}, "FlexibleArm": {"base.v0": 0.1}, "RPSystem": {},
         "RPRobot": {"rot.supply.mode": 1}, "RPAxes": {"rot.supply.mode": 1}}


def fmi3_path(fmu_dir, model: str) -> str:
    path = fmu_dir / "fmi3" / f"{model}.fmu"
    if not path.is_file():
        pytest.fail(f"missing FMI 3.0 FMU: {path}", pytrace=False)
    return str(path)


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_validate(fmu_dir, model):
    from fmpy.validation import validate_fmu

    problems = validate_fmu(fmi3_path(fmu_dir, model))
    assert problems == [], f"{model}: {problems}"


def columns(result, names):
    """Every output as a flat dict: FMI 3.0 arrays split into name[k] (1-based)."""
    out = {}
    for name in names:
        col = result[name].astype(float)  # Booleans (slider.stuck) as 0 and 1
        if col.ndim == 2:
            for k in range(col.shape[1]):
                out[f"{name}[{k + 1}]"] = col[:, k]
        else:
            out[name] = col
    return out


def compare(r2, r3, what):
    c2 = columns(r2, r2.dtype.names[1:])
    c3 = columns(r3, r3.dtype.names[1:])
    assert set(c3) == set(c2), what
    assert np.array_equal(r2["time"], r3["time"]), what
    for name, a in c2.items():
        peak = max(float(np.max(np.abs(a))), 1e-300)
        err = float(np.max(np.abs(a - c3[name])))
        assert err <= 1e-12 * peak, f"{what}: {name} differs by {err:.3g} (peak {peak:.3g})"


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize(
    "options",
    [{}, {"use_event_mode": True}, {"use_event_mode": True, "early_return_allowed": True}],
    ids=["plain", "event-mode", "event-mode+early-return"],
)
def test_fmi3_co_simulation_equals_fmi2(fmu_path, fmu_dir, model, options):
    from fmpy import simulate_fmu

    kw = dict(stop_time=0.3, output_interval=1e-3, start_values=START[model])
    r2 = simulate_fmu(fmu_path(model), **kw)
    r3 = simulate_fmu(fmi3_path(fmu_dir, model), **kw, **options)
    compare(r2, r3, f"{model} CS {options}")


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_model_exchange_equals_fmi2(fmu_path, fmu_dir, model):
    from fmpy import simulate_fmu

    kw = dict(stop_time=0.3, output_interval=1e-3, start_values=START[model], fmi_type="ModelExchange")
    r2 = simulate_fmu(fmu_path(model), **kw)
    r3 = simulate_fmu(fmi3_path(fmu_dir, model), **kw)
    compare(r2, r3, f"{model} ME")


def test_fmi3_ramp_end_in_event_mode(fmu_path, fmu_dir):
    """With the V/f soft start the ramp end is a time event: with Event Mode and early return
    the step stops there, so the run differs from FMI 2.0 only by that split step, within the
    integrator's tolerance."""
    from fmpy import simulate_fmu

    kw = dict(stop_time=0.2, output_interval=1e-3, start_values={"supply.mode": 2, "supply.t_ramp": 0.0505})
    r2 = simulate_fmu(fmu_path("RPSystem"), **kw)
    r3 = simulate_fmu(fmi3_path(fmu_dir, "RPSystem"), use_event_mode=True, early_return_allowed=True, **kw)
    speed2, speed3 = r2["motor.speed"], np.interp(r2["time"], r3["time"], r3["motor.speed"])
    assert np.max(np.abs(speed2 - speed3)) <= 1e-4 * np.max(np.abs(speed2))
    assert np.any(np.isclose(r3["time"], 0.0505, rtol=0, atol=1e-12)), "no communication point at the ramp end"


def test_fmi3_logging(fmu_dir):
    """An illegal start value is refused with a message naming it when logging is on."""
    from fmpy import simulate_fmu
    from fmpy.fmi1 import FMICallException

    messages = []

    def logger(env, status, category, message):
        messages.append(message.decode())

    with pytest.raises(FMICallException):
        simulate_fmu(
            fmi3_path(fmu_dir, "RPDrive"),
            stop_time=0.01,
            start_values={"motor.R": -1.0},
            debug_logging=True,
            logger=logger,
        )
    assert any("motor.R" in m for m in messages), messages
