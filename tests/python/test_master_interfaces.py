"""What libcosim and ecos see of each FMU, and what they log while loading it.

One child process per master (cosim_engines.task_libcosim_interfaces / task_ecos_interfaces)
loads all five FMI 2.0 FMUs (ecos also the five FMI 3.0 ones; libcosimpy 0.0.6 reads FMI 1.0
and 2.0 only), sets every parameter and input that each model description declares (the
Integer modes to a value other than their default), runs 10 steps of 1e-4 s and reads each
parameter back. The test fails when a master misses a declared parameter or input, reads one
back with another value, or logs an "[error]" line (FMI Library's complaint about an FMI 2.0
independent variable `time` was one).

The one known gap, asserted exactly: ecos 0.7.2 skips FMI 3.0 Enumeration variables ("Variable
named 'supply.mode' is of unsupported type, skipping"), so of an FMI 3.0 FMU it misses the
modes, which the FMI 3.0 descriptions keep as Enumerations (docs/tools.md says why; the FMI
2.0 FMU of the same model is the one to load in ecos to set them).
"""

from __future__ import annotations

import json

import pytest

from cosim_engines import shared
from rp_helpers import MODELS

ENGINES = ("libcosim", "ecos")


def models(fmu_dir, engine: str) -> dict:
    out = {m: str(fmu_dir / f"{m}.fmu") for m in MODELS}
    if engine == "ecos":
        out.update({f"{m}_fmi3": str(fmu_dir / "fmi3" / f"{m}.fmu") for m in MODELS})
    return out


@pytest.fixture(scope="module")
def jobs(fmu_dir):
    return {engine: shared(f"{engine}_interfaces", models=models(fmu_dir, engine)) for engine in ENGINES}


@pytest.mark.parametrize("engine", ENGINES)
def test_the_master_sees_and_sets_every_parameter_and_input(jobs, fmu_dir, engine):
    report = json.loads(jobs[engine].result()["report"])
    assert sorted(report) == sorted(models(fmu_dir, engine))
    for inst, seen in report.items():
        n = len(seen["declared"])
        print(f"{engine} {inst}: sees {n - len(seen['missing'])} of {n} parameters and inputs"
              + (f" ({seen['listed']} variables listed)" if "listed" in seen else "")
              + (f"; not {', '.join(seen['missing'])}" if seen["missing"] else ""))
    for inst, seen in report.items():
        # FMI 2.0 declares no Enumeration; ecos skips FMI 3.0's.
        expected = seen["enumerations"] if (engine, inst.endswith("_fmi3")) == ("ecos", True) else []
        assert seen["missing"] == expected, f"{engine} misses {inst}'s {seen['missing']}"
        assert not seen["differ"], f"{engine} read back other values of {inst}: {seen['differ']}"
        if not inst.endswith("_fmi3"):
            assert not seen["enumerations"], f"{inst}: FMI 2.0 declares {seen['enumerations']} Enumeration"


@pytest.mark.parametrize("engine", ENGINES)
def test_loading_logs_no_error(jobs, engine):
    r = jobs[engine].result()
    lines = [line for line in r["_output"].splitlines() if "[error]" in line.lower()]
    print(f"{engine}: {len(r['_output'].splitlines())} lines of output, {len(lines)} with [error]; "
          f"child process {r['_seconds']:.2f} s")
    assert not lines, "\n".join(lines[:20])
