"""FMPy's container FMU (fmpy.container_fmu) wraps RPDrive + FlexibleArm into one FMU, and FMPy
simulates it like any other co-simulation FMU: it matches RPSystem.

Two traps of FMPy 0.3.32's container, both still present in that version (checked, see
cosim_engines.task_container): the generated container.json names the connections' type
"Real" where the container's binary expects "Float64" (the variables' types are translated,
the connections' are not), so container.json is patched; and the binary refuses value
reference 0 for a container variable, so the container keeps `time` at value reference 0.
"""

from __future__ import annotations

import pytest

from cosim_engines import peak, reference, shared

FREQS = (30.0, 50.0)


@pytest.fixture(scope="module")
def ref(fmu_dir):
    return reference(str(fmu_dir))


@pytest.fixture(scope="module")
def runs(fmu_dir, ref, tmp_path_factory):
    jobs = {
        f: shared("container", drive=str(fmu_dir / "RPDrive.fmu"), arm=str(fmu_dir / "FlexibleArm.fmu"), f=f,
                  m_residual=ref["m_residual"], workdir=str(tmp_path_factory.mktemp(f"container{f:g}")))
        for f in FREQS
    }
    return jobs


@pytest.mark.parametrize("f", FREQS)
def test_container_matches_rpsystem(runs, ref, f):
    r = runs[f].result()
    print(r["_output"].strip())
    assert r["patched_connections"] in (0, 2)
    t = r["time"]
    assert len(t) == len(ref[f]["time"]) and abs(t[-1] - 1.0) < 1e-9
    c, s = peak(r["arm.w_tip"]), peak(ref[f]["arm.w_tip"])
    rel = c / s - 1
    print(f"container at {f} Hz: peak |arm.w_tip| {c * 1e3:.4f} mm, RPSystem {s * 1e3:.4f} mm ({rel:+.3%}); "
          f"final motor.speed {r['motor.speed'][-1]:.5f} against {ref[f]['motor.speed'][-1]:.5f} rad/s")
    assert abs(rel) <= 0.01
    assert r["motor.speed"][-1] == pytest.approx(ref[f]["motor.speed"][-1], rel=1e-3)
