"""Log messages of the FMU reach FMPy's logger callbacks, and debug logging does not break a run."""

from __future__ import annotations

import math
import re

import pytest

from rp_helpers import LOG_LABELS, _logged_simulation, _unknown_value_reference, run_isolated


def test_debug_logging_with_fmi_call_logger(fmu_path):
    out = run_isolated(_logged_simulation, fmu_path("RPSystem"), 0.05)
    calls, messages, r = out["calls"], out["messages"], out["result"]
    print(f"{len(calls)} FMI calls logged, {len(messages)} FMU log messages")
    for m in messages[:20]:
        print(f"  [{LOG_LABELS[m[1]]}] {m[0]} {m[2]}: {m[3]}")
    for fn in ("fmi2Instantiate", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
               "fmi2ExitInitializationMode", "fmi2DoStep", "fmi2Terminate", "fmi2FreeInstance"):
        assert any(c.startswith(fn) for c in calls), f"{fn} was not called (or not logged)"
    assert sum(c.startswith("fmi2DoStep") for c in calls) == 50
    # Every FMI call that returns a status returned OK (FMPy writes it as '-> OK').
    bad = [c for c in calls if re.search(r"-> (WARNING|DISCARD|ERROR|FATAL|PENDING)", c)]
    assert bad == [], bad
    assert sum(c.endswith("-> OK") for c in calls) >= 50
    # No message claims an error during a normal run.
    assert [m for m in messages if m[1] >= 3] == []
    assert r["time"][-1] == pytest.approx(0.05, abs=1e-9)
    assert math.isfinite(float(r["motor.speed"][-1])) and r["motor.speed"][-1] > 0


def test_unknown_value_reference_is_logged(fmu_path):
    out = run_isolated(_unknown_value_reference, fmu_path("RPSystem"))
    new = out["messages"][out["n_before"]:]
    for m in out["messages"]:
        print(f"  [{LOG_LABELS[m[1]]}] {m[0]} {m[2]}: {m[3]}")
    assert out["error"] is not None, "fmi2GetReal with value reference 99999 did not fail"
    assert "status 3" in out["error"], out["error"]
    assert new, "the FMU returned an error without logging a message"
    assert any(m[1] == 3 for m in new), f"no message with status fmi2Error: {new}"
    assert any("99999" in m[3] for m in new), f"no message names the value reference 99999: {new}"
    assert all(m[0] == "bad_vr" for m in new), "messages carry the wrong instance name"
