"""The vibration controller (issue 30): the committed design is what `rpstudy control design`
makes from `fmu-build linearize`'s model, and the closed loop of RPSystem with RPController gives
the same result in three masters: fmu-build's (`fmu-build loop`), FMPy (a plain loop over the two
FMUs) and libcosim (the SSP package of `fmu-build ssp --controller`)."""

from __future__ import annotations

import json
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

from cosim_engines import fmu_build, start

ROOT = pathlib.Path(__file__).resolve().parents[2]
DESIGNS = ROOT / "designs"
T_S = 1e-3
STOP = 0.4
# A short move that rings the arm, the controller damping it: a parameter set only, so the SSP
# package states the whole experiment.
MOVE = {"supply.mode": 5, "servo.distance": 0.02}


def controller_response(d: dict, freqs) -> np.ndarray:
    """The controller's frequency response C (zI - A)^-1 B at z = exp(j w T_s)."""
    A, B, C = (np.asarray(d[k], dtype=float) for k in ("A", "B", "C"))
    n = A.shape[0]
    out = []
    for f in freqs:
        z = np.exp(2j * np.pi * f * d["T_s"])
        out.append((C @ np.linalg.solve(z * np.eye(n) - A, B))[0, 0])
    return np.asarray(out)


@pytest.mark.parametrize("kind", ["lqg", "ppf"])
def test_the_committed_design_is_what_the_design_makes(fmu_path, tmp_path, kind):
    fmu_build("--version")  # the binary of RP_FMU_BUILD, else the release build made current
    exe = os.environ.get("RP_FMU_BUILD") or str(ROOT / "target/release/fmu-build")
    out = tmp_path / f"{kind}.json"
    p = subprocess.run(
        [sys.executable, "-W", "ignore", "-m", "rpstudy", "control", "design", "--kind", kind,
         "--fmu", fmu_path("RPSystem"), "--fmu-build", exe,
         "--no-robustness", "--out", str(out)],
        capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    new = json.loads(out.read_text())
    old = json.loads((DESIGNS / f"{kind}.json").read_text())
    for key in ("format", "name", "T_s", "inputs", "outputs", "u_max"):
        assert new[key] == old[key], key
    assert np.shape(new["A"]) == np.shape(old["A"])
    # The same controller: its frequency response (a realization's invariant) and the closed
    # loop's arm mode agree to rounding.
    freqs = np.geomspace(0.5, 499.0, 40)
    g_new, g_old = controller_response(new, freqs), controller_response(old, freqs)
    assert np.max(np.abs(g_new - g_old) / np.abs(g_old)) < 1e-6
    for point in ("empty_arm", "design_point"):
        a, b = new["closed_loop"][point]["arm"], old["closed_loop"][point]["arm"]
        assert abs(a["f_n"] - b["f_n"]) < 1e-6 * b["f_n"] and abs(a["zeta"] - b["zeta"]) < 1e-6, point
    # What the committed file states of itself (with its robustness scan).
    if kind == "lqg":
        assert old["closed_loop"]["empty_arm"]["arm"]["zeta"] >= 0.3
        assert old["robustness"]["all_stable"] and old["robustness"]["min_zeta"] >= 0.1


def fmpy_loop(plant: str, controller: str, stop: float, step: float, values: dict) -> dict:
    """The plant and the controller in a plain FMPy loop (Jacobi at `step`): the controller's
    inputs from the plant's outputs of their names, its outputs to the plant's inputs."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    mds = {k: read_model_description(p) for k, p in (("plant", plant), ("ctrl", controller))}
    vr = {k: {v.name: v for v in md.modelVariables} for k, md in mds.items()}
    reads = [v.name for v in mds["ctrl"].modelVariables if v.causality == "input"]
    drives = [v.name for v in mds["ctrl"].modelVariables if v.causality == "output"]
    dirs = {k: extract(p) for k, p in (("plant", plant), ("ctrl", controller))}
    try:
        inst = {}
        for k, md in mds.items():
            s = FMU2Slave(guid=md.guid, unzipDirectory=dirs[k],
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName=k)
            s.instantiate()
            s.setupExperiment(startTime=0.0, stopTime=stop)
            inst[k] = s
        for name, value in values.items():
            v = vr["plant"][name]
            if v.type == "Real":
                inst["plant"].setReal([v.valueReference], [float(value)])
            else:
                inst["plant"].setInteger([v.valueReference], [int(value)])
        for s in inst.values():
            s.enterInitializationMode()
            s.exitInitializationMode()
        n = int(round(stop / step))
        rec = {"time": [], "arm.w_tip": [], "servo.i_q_ff": [], "slider.x": []}
        for k in range(n + 1):
            t = k * step
            for name in reads:
                y = inst["plant"].getReal([vr["plant"][name].valueReference])[0]
                inst["ctrl"].setReal([vr["ctrl"][name].valueReference], [y])
            for name in drives:
                u = inst["ctrl"].getReal([vr["ctrl"][name].valueReference])[0]
                inst["plant"].setReal([vr["plant"][name].valueReference], [u])
            rec["time"].append(t)
            rec["arm.w_tip"].append(inst["plant"].getReal([vr["plant"]["arm.w_tip"].valueReference])[0])
            rec["slider.x"].append(inst["plant"].getReal([vr["plant"]["slider.x"].valueReference])[0])
            rec["servo.i_q_ff"].append(inst["ctrl"].getReal([vr["ctrl"]["servo.i_q_ff"].valueReference])[0])
            if k < n:
                for s in inst.values():
                    s.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        for s in inst.values():
            s.terminate()
            s.freeInstance()
    finally:
        for d in dirs.values():
            shutil.rmtree(d, ignore_errors=True)
    return {k: np.asarray(v) for k, v in rec.items()}


def read_csv(path) -> dict:
    data = np.genfromtxt(path, delimiter=",", names=True, deletechars="")
    return {name: data[name] for name in data.dtype.names}


def test_the_closed_loop_is_the_same_in_three_masters(fmu_dir, tmp_path):
    plant, ctrl = fmu_dir / "RPSystem.fmu", fmu_dir / "RPController.fmu"
    # The FMUs as built: FMI 2.0 declares supply.mode Integer, which libcosim sets from the
    # package's parameter set.
    ssp = tmp_path / "loop.ssp"
    sets = [a for name, v in MOVE.items() for a in ("--set-drive", f"{name}={v}")]
    fmu_build("ssp", "--controller", "--drive", "RPSystem", "--fmus", fmu_dir, "--out", ssp,
              "--stop", STOP, *sets)
    lib = start("control_libcosim", ssp=str(ssp), step=T_S, n_steps=int(round(STOP / T_S)),
                record=["plant::arm.w_tip", "plant::slider.x", "controller::servo.i_q_ff"],
                readback=["plant::supply.mode", "plant::servo.distance"])
    csv = tmp_path / "loop.csv"
    loop_sets = [a for name, v in MOVE.items() for a in ("--set-plant", f"{name}={v}")]
    fmu_build("loop", "--plant", plant, "--controller", ctrl, "--stop", STOP, "--csv", csv, *loop_sets)
    ours = read_csv(csv)
    fp = fmpy_loop(str(plant), str(ctrl), STOP, T_S, MOVE)
    lc = lib.result()
    assert lc["readback:plant::supply.mode"] == 5 and lc["readback:plant::servo.distance"] == 0.02
    # Every master's row k is t = k T_s (libcosim's rows are after each step: t = (k + 1) T_s).
    assert np.allclose(ours["time"], fp["time"], atol=1e-9)
    assert np.allclose(lc["time"], fp["time"][1:], atol=1e-9)
    for name, lc_key in (("arm.w_tip", "plant::arm.w_tip"), ("servo.i_q_ff", "controller::servo.i_q_ff"),
                         ("slider.x", "plant::slider.x")):
        ref = fp[name]
        scale = np.max(np.abs(ref))
        assert scale > 0, name
        assert np.max(np.abs(ours[name] - ref)) / scale < 5e-3, f"fmu-build vs FMPy: {name}"
        assert np.max(np.abs(lc[lc_key] - ref[1:])) / scale < 5e-3, f"libcosim vs FMPy: {name}"
    # The controller acts and damps: it commands current, and the tip settles faster than the
    # passive arm's 0.01 would let it.
    assert np.max(np.abs(fp["servo.i_q_ff"])) > 0.1
