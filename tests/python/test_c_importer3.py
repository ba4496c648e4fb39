"""RPSystem as FMI 3.0 driven by a plain C host (tests/c/run_fmu3.c) compiled against FMPy's
copy of the official fmi3Functions.h: all 75 symbols resolved, co-simulation with Event Mode,
FMU state, bad calls, model exchange; the result agrees with FMPy on the same FMU."""

from __future__ import annotations

import math
import os
import pathlib
import re
import shutil
import subprocess
import zipfile
import xml.etree.ElementTree as ET

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCE = ROOT / "tests" / "c" / "run_fmu3.c"


def test_c_host_runs_rpsystem_fmi3(fmu_dir, tmp_path):
    import fmpy
    from fmpy import simulate_fmu

    headers = os.path.join(os.path.dirname(fmpy.__file__), "c-code")
    assert os.path.isfile(os.path.join(headers, "fmi3Functions.h")), headers
    gcc = shutil.which("gcc")
    assert gcc, "gcc is needed to build tests/c/run_fmu3.c"
    exe = tmp_path / "run_fmu3"
    cmd = [gcc, "-std=gnu11", "-O2", "-Wall", "-Wextra", "-Werror", "-I", headers, str(SOURCE),
           "-o", str(exe), "-ldl", "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    assert proc.returncode == 0, f"{' '.join(cmd)} failed:\n{proc.stdout}{proc.stderr}"

    fmu = fmu_dir / "fmi3" / "RPSystem.fmu"
    with zipfile.ZipFile(fmu) as zf:
        zf.extractall(tmp_path / "x")
        root = ET.fromstring(zf.read("modelDescription.xml"))
    vrs = {v.get("name"): v.get("valueReference") for v in root.find("ModelVariables")}
    so = tmp_path / "x" / "binaries" / "x86_64-linux" / "RPSystem.so"
    args = [str(exe), str(so), root.get("instantiationToken"), vrs["supply.f"], vrs["motor.speed"],
            vrs["arm.w_tip"], "30"]
    run = subprocess.run(args, capture_output=True, text=True, timeout=300, stdin=subprocess.DEVNULL)
    print(run.stdout[-3000:], run.stderr[-3000:])
    assert run.returncode == 0, run.stderr
    assert "SYMBOLS 75" in run.stdout and "VERSION 3.0" in run.stdout
    assert "RESTORED identical" in run.stdout and "BADCALLS ok" in run.stdout
    m = re.search(r"^RESULT speed=(\S+) w_tip=(\S+)$", run.stdout, re.M)
    speed, w_tip = float(m.group(1)), float(m.group(2))
    assert speed == pytest.approx(2 * math.pi * 30 / 4, rel=0.005)
    ref = simulate_fmu(str(fmu), stop_time=1.0, output_interval=1e-3, start_values={"supply.f": 30.0})
    assert speed == pytest.approx(ref["motor.speed"][-1], rel=1e-12)
    assert w_tip == pytest.approx(ref["arm.w_tip"][-1], rel=1e-9, abs=1e-15)
    # Bad calls were logged with FMI 3.0's plain message (loggingOn was true for cs).
    assert re.search(r"^\[LOG 3 logStatusError\] fmi3GetFloat64: unknown value reference 99999", run.stdout, re.M)
    assert "ME nx=21" in run.stdout
