"""A foreign FMU: a V/f soft-start controller written in Python (foreign/VfController.py) and
packed by PythonFMU (`pythonfmu build`), co-simulated with RPDrive in its external-voltage mode
(supply.mode = 4) by ecos and by libcosim. The controller ramps the frequency to 30 Hz over
0.1 s with U = k_U psi_f 2 pi f(t) and sends u_a, u_b, u_c = U cos(theta - phi_k); the drive
must settle at the synchronous speed 2 pi 30 / 4 = 47.12 rad/s (450 r/min).

The drive's own supply.f is set to 50 Hz in these runs: the speed can only come out at
450 r/min if the drive runs on the controller's voltages.

The drive is the FMU as built: FMI 2.0 declares supply.mode Integer, so both masters set it
(libcosim and ecos drop FMI 2.0 Enumeration variables from an FMU's interface).
"""

from __future__ import annotations

import math
import pathlib
import subprocess
import sys
import zipfile

import numpy as np
import pytest

from cosim_engines import _pythonfmu_models, shared
from rp_helpers import result_of, start_simulation

HERE = pathlib.Path(__file__).resolve().parent
SYNC = 2 * math.pi * 30.0 / 4
CONNECTIONS = [(f"ctrl::u_{k}", f"drive::supply.u_{k}") for k in "abc"]


@pytest.fixture(scope="module")
def controller(tmp_path_factory) -> pathlib.Path:
    d = tmp_path_factory.mktemp("pythonfmu")
    cmd = [sys.executable, "-m", "pythonfmu", "build", "-f", str(HERE / "foreign" / "VfController.py"), "-d", str(d)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300, stdin=subprocess.DEVNULL)
    assert proc.returncode == 0, f"{' '.join(cmd)} failed:\n{proc.stdout}{proc.stderr}"
    fmu = d / "VfController.fmu"
    assert fmu.is_file(), proc.stdout + proc.stderr
    return fmu


@pytest.fixture(scope="module")
def drive(fmu_dir) -> pathlib.Path:
    return fmu_dir / "RPDrive.fmu"


@pytest.fixture(scope="module")
def runs(controller, drive, fmu_dir):
    models = {"ctrl": str(controller), "drive": str(drive)}
    record = ["drive::motor.speed", "ctrl::f_now"]
    readback = ["drive::supply.mode", "drive::supply.f"]
    return {
        "ecos": shared("ecos", models=models, connections=CONNECTIONS, record=record, readback=readback,
                       parameters={"drive::supply.mode": 4, "drive::supply.f": 50.0, "ctrl::f": 30.0}),
        "libcosim": shared("libcosim", models=models, connections=CONNECTIONS, record=record, readback=readback,
                           integers={"drive::supply.mode": 4}, reals={"drive::supply.f": 50.0, "ctrl::f": 30.0}),
        # The same soft start from the drive's own supply (mode ramp), for comparison.
        "internal": start_simulation(str(fmu_dir / "RPDrive.fmu"), fmi_type="CoSimulation", stop_time=1.0,
                                     output_interval=1e-4, output=["motor.speed"],
                                     start_values={"supply.mode": 2, "supply.t_ramp": 0.1, "supply.f": 30.0}),
    }


def test_controller_is_a_pythonfmu_fmu(controller):
    with zipfile.ZipFile(controller) as z:
        md = z.read("modelDescription.xml").decode()
        names = z.namelist()
    assert 'generationTool="PythonFMU' in md
    assert "binaries/linux64/VfController.so" in names
    assert "resources/VfController.py" in names


def test_the_children_know_which_models_are_pythonfmu_ones(controller, drive):
    """The engine children leave without the exit handlers exactly when a PythonFMU model is
    loaded (its binary reads freed memory at exit; cosim_engines._main)."""
    models = {"ctrl": str(controller), "drive": str(drive), "remote": "proxyfmu://localhost:1?file=x.fmu"}
    assert _pythonfmu_models({"models": models}) == [str(controller)]
    assert _pythonfmu_models({"models": {"drive": str(drive)}}) == []
    assert _pythonfmu_models({"ssp": "x.ssp"}) == []


@pytest.mark.parametrize("engine", ["ecos", "libcosim"])
def test_drive_reaches_the_commanded_speed(runs, engine):
    r = runs[engine].result()
    assert r["readback:drive::supply.mode"] == 4
    assert r["readback:drive::supply.f"] == 50.0
    t, w = r["time"], r["drive::motor.speed"]
    assert r["ctrl::f_now"][-1] == 30.0
    mean = float(np.mean(w[t >= 0.5]))
    print(f"{engine}: VfController + RPDrive: mean speed over 0.5-1 s {mean:.5f} rad/s "
          f"({mean * 30 / math.pi:.3f} r/min), final {w[-1]:.5f}, commanded {SYNC:.5f}; loop {r['wall']:.2f} s")
    assert mean == pytest.approx(SYNC, rel=0.005)
    assert np.max(np.abs(w[t >= 0.5] / SYNC - 1)) < 0.005


@pytest.mark.parametrize("engine", ["ecos", "libcosim"])
def test_foreign_soft_start_matches_the_drives_own(runs, engine):
    """The controller states the drive's own ramp law; only the sample-and-hold of the voltages
    over a 0.1 ms step separates the two runs."""
    r = runs[engine].result()
    internal = result_of(runs["internal"], "RPDrive, internal ramp")
    w, wi = r["drive::motor.speed"], internal["motor.speed"][1:]
    dev = float(np.max(np.abs(w - wi)))
    print(f"{engine}: largest speed difference from the drive's internal V/f ramp {dev:.4f} rad/s "
          f"({dev / SYNC:.3%} of the synchronous speed)")
    assert dev < 0.005 * SYNC
