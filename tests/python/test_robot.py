"""The whole robot split in two real co-simulation masters, libcosim and ecos (each run in its
own child process, cosim_engines.py), 1 s at a 1e-4 s step: RPAxes (both motors, the frame,
the screw and the slider) + FlexibleArm, connected as docs/robot.md says (the frame's rate
and the base's accelerations to the arm, the arm's reaction and its state-dependent inertia
to the drive, the arm's rigid share as the drive's payload read from the arm FMU), reproduce
RPRobot's peak tip deflection (FMPy) within 1 % for a rotation start, a translation start and
both at once; and so does the SSP package of `fmu-build ssp --drive RPAxes`, with the two
supply modes bound in its parameter set.

The FMUs are used as built: FMI 2.0 declares the modes Integer, which both masters see, so they
are set as integers through the masters' APIs and bound as ssv:Integer in the package.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile

import pytest

from cosim_engines import (
    ROBOT_COUPLING, ROBOT_PAYLOAD, ROBOT_STARTS, fmu_build, peak, shared, start,
)

ENGINES = ("libcosim", "ecos")
RECORD = ["arm::arm.w_tip", "axes::rot.omega", "axes::slider.v"]
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


@pytest.fixture(scope="module")
def payload(fmu_dir):
    return start("payload", fmu=str(fmu_dir / "FlexibleArm.fmu")).result()


@pytest.fixture(scope="module")
def reference(fmu_dir):
    """RPRobot in FMPy for each start."""
    jobs = {name: start("fmpy_robot", fmu=str(fmu_dir / "RPRobot.fmu"),
                        start_values={"supply.mode": trans, "rot.supply.mode": rot})
            for name, (trans, rot) in ROBOT_STARTS.items()}
    return {name: j.result() for name, j in jobs.items()}


def split_job(fmu_dir, payload, engine: str, case: str):
    trans, rot = ROBOT_STARTS[case]
    models = {"axes": str(fmu_dir / "RPAxes.fmu"), "arm": str(fmu_dir / "FlexibleArm.fmu")}
    reals = {f"axes::{to}": payload[src] for src, to in ROBOT_PAYLOAD}
    modes = {"axes::supply.mode": trans, "axes::rot.supply.mode": rot}
    readback = [f"axes::{to}" for _, to in ROBOT_PAYLOAD] + list(modes)
    if engine == "libcosim":
        return shared("libcosim", models=models, reals=reals, integers=modes, connections=ROBOT_COUPLING,
                      record=RECORD, readback=readback)
    return shared("ecos", models=models, parameters={**reals, **modes}, connections=ROBOT_COUPLING,
                  record=RECORD, readback=readback)


@pytest.fixture(scope="module")
def jobs(fmu_dir, payload, reference):
    return {(engine, case): split_job(fmu_dir, payload, engine, case)
            for engine in ENGINES for case in ROBOT_STARTS}


def test_the_payload_comes_from_the_arm(payload):
    # docs/robot.md: m_a - Gamma.Gamma, m_a, m_a L / 2 - Gamma.Lambda, m_a L^2 / 3 - Lambda.Lambda.
    assert payload["arm.m_residual"] == pytest.approx(0.0190, abs=5e-4)
    assert payload["arm.m"] == pytest.approx(0.1421, abs=1e-4)
    assert 0 < payload["arm.s_residual"] < 0.1421 * 0.35 / 2
    assert 0 < payload["arm.J_residual"] < 0.1421 * 0.35 ** 2 / 3


@pytest.mark.parametrize("case", list(ROBOT_STARTS))
@pytest.mark.parametrize("engine", ENGINES)
def test_split_reproduces_rprobot(jobs, reference, payload, engine, case):
    r = jobs[(engine, case)].result()
    trans, rot = ROBOT_STARTS[case]
    assert r["readback:axes::supply.mode"] == trans and r["readback:axes::rot.supply.mode"] == rot
    for src, to in ROBOT_PAYLOAD:
        assert r[f"readback:axes::{to}"] == payload[src]
    split, whole = peak(r["arm::arm.w_tip"]), peak(reference[case]["arm.w_tip"])
    rel = split / whole - 1
    print(f"{engine}, {case} start: peak |arm.w_tip| {split * 1e3:.4f} mm, RPRobot {whole * 1e3:.4f} mm "
          f"({rel:+.3%}); frame {r['axes::rot.omega'][-1]:.5f} rad/s, slider {r['axes::slider.v'][-1]:.5f} m/s")
    assert abs(rel) <= 0.01
    # The started axes reach their synchronous speeds: 2 pi 30 / (4 50) rad/s, 75 mm/s.
    if rot == 1:
        assert r["axes::rot.omega"][-1] == pytest.approx(2 * 3.141592653589793 * 30 / 200, rel=0.01)
    if trans == 1:
        assert r["axes::slider.v"][-1] == pytest.approx(0.075, rel=0.01)


def test_engines_agree_on_the_split(jobs):
    for case in ROBOT_STARTS:
        a = jobs[("libcosim", case)].result()["arm::arm.w_tip"]
        b = jobs[("ecos", case)].result()["arm::arm.w_tip"]
        print(f"{case}: peak |w_tip| libcosim {peak(a) * 1e3:.6f} mm, ecos {peak(b) * 1e3:.6f} mm")
        assert peak(a) == pytest.approx(peak(b), rel=1e-6)


@pytest.fixture(scope="module")
def ssp_packages(fmu_dir, tmp_path_factory):
    """`fmu-build ssp --drive RPAxes` per start, the supply modes bound with --set-drive: the
    package is all a master gets (the FMUs inside are the built ones)."""
    d = tmp_path_factory.mktemp("robot_ssp")
    out = {}
    for case, (trans, rot) in ROBOT_STARTS.items():
        out[case] = d / f"RPAxesArm_{case}.ssp"
        proc = fmu_build("ssp", "--fmus", fmu_dir, "--drive", "RPAxes", "--out", out[case],
                         "--set-drive", f"supply.mode={trans}", "--set-drive", f"rot.supply.mode={rot}")
        print(proc.stdout)
    return out


def test_ssp_connects_and_binds_the_whole_robot(ssp_packages, payload, fmu_dir):
    with zipfile.ZipFile(ssp_packages["rotation"]) as z:
        for model in ("RPAxes", "FlexibleArm"):
            assert z.read(f"resources/{model}.fmu") == (fmu_dir / f"{model}.fmu").read_bytes()
        assert z.namelist() == ["SystemStructure.ssd", "resources/RPAxes.fmu", "resources/FlexibleArm.fmu"]
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    conns = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
             for c in root.findall("ssd:System/ssd:Connections/ssd:Connection", NS)]
    # The package names the drive component "drive".
    def ends(ident):
        inst, var = ident.split("::")
        return ("drive" if inst == "axes" else inst), var
    want = [(*ends(a), *ends(b)) for a, b in ROBOT_COUPLING]
    assert sorted(conns) == sorted(want)
    drive = root.find("ssd:System/ssd:Elements/ssd:Component[@name='drive']", NS)
    pset = drive.find("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet", NS)
    values = {p.get("name"): (p.find("ssv:Real", NS), p.find("ssv:Integer", NS))
              for p in pset.findall("ssv:Parameters/ssv:Parameter", NS)}
    for src, to in ROBOT_PAYLOAD:
        assert float(values[to][0].get("value")) == payload[src]
    trans, rot = ROBOT_STARTS["rotation"]
    assert values["supply.mode"][1].get("value") == str(trans)
    assert values["rot.supply.mode"][1].get("value") == str(rot)


@pytest.mark.parametrize("case", list(ROBOT_STARTS))
@pytest.mark.parametrize("engine", ENGINES)
def test_ssp_reproduces_rprobot(ssp_packages, reference, engine, case):
    record = ["arm::arm.w_tip", "drive::rot.phi"]
    readback = ["drive::supply.mode", "drive::rot.supply.mode"]
    if engine == "libcosim":
        r = shared("libcosim", ssp=str(ssp_packages[case]), step_from_ssp=True, record=record,
                   readback=readback).result()
    else:
        r = shared("ecos", ssp=str(ssp_packages[case]), parameter_set="initialValues", record=record,
                   readback=readback).result()
    # The package's bindings reached the drive.
    assert (r["readback:drive::supply.mode"], r["readback:drive::rot.supply.mode"]) == ROBOT_STARTS[case]
    split, whole = peak(r["arm::arm.w_tip"]), peak(reference[case]["arm.w_tip"])
    rel = split / whole - 1
    print(f"{engine} from SSP, {case} start: peak |arm.w_tip| {split * 1e3:.4f} mm ({rel:+.3%} against RPRobot)")
    assert abs(rel) <= 0.01
