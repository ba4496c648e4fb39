"""The FMI 3.0 FMUs in ecos (ecospy 0.7.2, its FMI 3.0 co-simulation support), in a child
process (cosim_engines.py), 1 s at a 1e-4 s step, 30 Hz direct start: RPDrive + FlexibleArm
both as FMI 3.0, and mixed (the FMI 2.0 drive with the FMI 3.0 arm), match RPSystem's peak tip
deflection as the FMI 2.0 pair does, and the FMI 2.0 pair's run exactly."""

from __future__ import annotations

import pytest

from cosim_engines import COUPLED_READBACK, COUPLED_RECORD, COUPLING, DRIVE_PAYLOAD, peak, reference, shared

F = 30.0


def ecos_pair(drive: str, arm: str, m_residual: float):
    return shared("ecos", models={"drive": drive, "arm": arm},
                  parameters={"drive::supply.f": F, f"drive::{DRIVE_PAYLOAD}": m_residual},
                  connections=COUPLING, record=COUPLED_RECORD, readback=COUPLED_READBACK)


@pytest.fixture(scope="module")
def runs(fmu_dir):
    d = str(fmu_dir)
    ref = reference(d)
    m = ref["m_residual"]
    jobs = {
        "fmi2": ecos_pair(f"{d}/RPDrive.fmu", f"{d}/FlexibleArm.fmu", m),
        "fmi3": ecos_pair(f"{d}/fmi3/RPDrive.fmu", f"{d}/fmi3/FlexibleArm.fmu", m),
        "mixed": ecos_pair(f"{d}/RPDrive.fmu", f"{d}/fmi3/FlexibleArm.fmu", m),
    }
    return ref, {k: j.result() for k, j in jobs.items()}


@pytest.mark.parametrize("pair", ["fmi3", "mixed"])
def test_ecos_fmi3_pair_matches_rpsystem_and_the_fmi2_pair(runs, pair):
    ref, r = runs
    got, fmi2 = r[pair], r["fmi2"]
    system = peak(ref[F]["arm.w_tip"])
    rel = peak(got["arm::arm.w_tip"]) / system - 1
    diff = max(abs(a - b) for a, b in zip(got["arm::arm.w_tip"], fmi2["arm::arm.w_tip"]))
    print(f"ecos {pair}: peak |arm.w_tip| {peak(got['arm::arm.w_tip']) * 1e3:.4f} mm, RPSystem "
          f"{system * 1e3:.4f} mm ({rel:+.3%}); largest difference from the FMI 2.0 pair {diff:.3g} m")
    assert got["readback:drive::supply.f"] == F
    assert abs(rel) <= 0.01
    assert diff <= 1e-12 * peak(fmi2["arm::arm.w_tip"])
