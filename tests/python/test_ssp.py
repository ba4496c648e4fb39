"""`fmu-build ssp` packs RPDrive + FlexibleArm as an SSP 1.0 system, and both masters run it.

What the engines take from the package (their loaders were read, and this module tests it):
- libcosim (`CosimExecution.from_ssp_file`): the components, the connections, the first
  parameter set of each component (inline `ssd:ParameterValues` or a `.ssv` file), and the
  step size of the `com.opensimulationplatform` annotation of `ssd:DefaultExperiment`
  (`osp:FixedStepAlgorithm baseStepSize`); it ignores stopTime. A binding that names no
  variable only draws a warning, hence the read-back.
- ecos (`EcosSimulation(ssp_path=...)`): the components, the connections and the parameter
  sets by name, applied by `init(parameter_set=name)` (an unknown name only warns); its Python
  API takes the step size from the caller, not from the annotation.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
import zipfile

import pytest

from cosim_engines import N_STEPS, STEP_NS, coupled_job, fmu_build, peak, reference, shared

FREQS = (30.0, 50.0)
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
READBACK = ["drive::supply.f", "drive::slider.m_payload"]
RECORD = ["drive::motor.speed", "arm::arm.w_tip"]


@pytest.fixture(scope="module")
def ref(fmu_dir):
    return reference(str(fmu_dir))


@pytest.fixture(scope="module")
def packages(fmu_dir, tmp_path_factory):
    d = tmp_path_factory.mktemp("ssp")
    out = {}
    for f in FREQS:
        path = d / f"RPDriveArm_{f:g}Hz.ssp"
        extra = [] if f == 30.0 else ["--set-drive", f"supply.f={f:g}"]
        proc = fmu_build("ssp", "--fmus", fmu_dir, "--out", path, *extra)
        print(proc.stdout)
        out[f] = path
    return out


@pytest.fixture(scope="module")
def jobs(packages, ref, fmu_dir):
    out = {}
    for f, path in packages.items():
        out[("libcosim", f)] = shared("libcosim", ssp=str(path), step_from_ssp=True, record=RECORD,
                                      readback=READBACK)
        out[("ecos", f)] = shared("ecos", ssp=str(path), parameter_set="initialValues", record=RECORD,
                                  readback=READBACK)
        for engine in ("libcosim", "ecos"):
            out[(engine, f, "api")] = coupled_job(str(fmu_dir), engine, f, ref["m_residual"])
    return out


def test_package_holds_the_ssd_and_both_fmus(packages, fmu_dir):
    with zipfile.ZipFile(packages[30.0]) as z:
        assert z.namelist() == ["SystemStructure.ssd", "resources/RPDrive.fmu", "resources/FlexibleArm.fmu"]
        for model in ("RPDrive", "FlexibleArm"):
            assert z.read(f"resources/{model}.fmu") == (fmu_dir / f"{model}.fmu").read_bytes()


@pytest.mark.parametrize("f", FREQS)
def test_ssd_is_valid_ssp_1_0_with_connections_and_parameters(packages, ref, f):
    from fmpy.ssp.ssd import read_ssd

    ssd = read_ssd(str(packages[f]), validate=True)  # raises on a schema violation
    assert ssd.version == "1.0"
    assert [(e.name, e.source) for e in ssd.system.elements] == [
        ("drive", "resources/RPDrive.fmu"), ("arm", "resources/FlexibleArm.fmu")]
    assert [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections] == [
        ("drive", "slider.a", "arm", "base.a"), ("arm", "arm.F_base", "drive", "slider.F_arm")]

    with zipfile.ZipFile(packages[f]) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    drive = root.find("ssd:System/ssd:Elements/ssd:Component[@name='drive']", NS)
    pset = drive.find("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet", NS)
    assert pset.get("name") == "initialValues"
    values = {p.get("name"): float(p.find("ssv:Real", NS).get("value")) for p in pset.findall("ssv:Parameters/ssv:Parameter", NS)}
    assert values == {"supply.f": f, "slider.m_payload": ref["m_residual"]}
    step = root.find("ssd:DefaultExperiment/ssd:Annotations/ssc:Annotation[@type='com.opensimulationplatform']"
                     "/osp:Algorithm/osp:FixedStepAlgorithm", NS)
    assert float(step.get("baseStepSize")) == 1e-4
    assert float(root.find("ssd:DefaultExperiment", NS).get("stopTime")) == 1.0


@pytest.mark.parametrize("f", FREQS)
@pytest.mark.parametrize("engine", ["libcosim", "ecos"])
def test_engine_runs_the_ssp_like_the_hand_built_system(jobs, ref, engine, f):
    r = jobs[(engine, f)].result()
    api = jobs[(engine, f, "api")].result()
    # The parameter binding reached the drive.
    assert r["readback:drive::supply.f"] == f
    assert r["readback:drive::slider.m_payload"] == ref["m_residual"]
    if engine == "libcosim":
        # No step size was passed: libcosim took 1e-4 s from the annotation.
        assert r["current_time_ns"] == N_STEPS * STEP_NS
    w, w_api = r["arm::arm.w_tip"], api["arm::arm.w_tip"]
    diff = float(max(abs(a - b) for a, b in zip(w, w_api)))
    rel = peak(w) / peak(ref[f]["arm.w_tip"]) - 1
    print(f"{engine} from SSP at {f} Hz: peak |w_tip| {peak(w) * 1e3:.4f} mm ({rel:+.3%} against RPSystem), "
          f"largest difference from the run built through the API {diff:.3g} m")
    assert abs(rel) <= 0.01
    assert diff <= 1e-9 * peak(w_api)


def test_the_modes_are_bound_as_integers(fmu_dir, tmp_path):
    """The modes are Integer variables in FMI 2.0, so the package binds them as Integers, which
    both masters apply (test_robot.py runs such a package)."""
    path = tmp_path / "x.ssp"
    fmu_build("ssp", "--fmus", fmu_dir, "--out", path, "--set-drive", "supply.mode=2")
    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    drive = root.find("ssd:System/ssd:Elements/ssd:Component[@name='drive']", NS)
    connector = drive.find("ssd:Connectors/ssd:Connector[@name='supply.mode']", NS)
    assert connector.get("kind") == "parameter" and connector.find("ssc:Integer", NS) is not None
    pset = drive.find("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet", NS)
    [mode] = [p for p in pset.findall("ssv:Parameters/ssv:Parameter", NS) if p.get("name") == "supply.mode"]
    assert mode.find("ssv:Integer", NS).get("value") == "2"


@pytest.fixture(scope="module")
def stop_package(fmu_dir, tmp_path_factory):
    """The 30 Hz start into an end stop at 20 mm, the Boolean `slider.stops` bound as
    `ssv:Boolean` beside the Real `slider.x_max`."""
    path = tmp_path_factory.mktemp("ssp_stop") / "RPDriveArm_stop.ssp"
    fmu_build("ssp", "--fmus", fmu_dir, "--out", path, "--set-drive", "slider.stops=true",
              "--set-drive", "slider.x_max=0.02")
    return path


@pytest.mark.parametrize("engine", ["libcosim", "ecos"])
def test_a_boolean_binding_reaches_the_drive_and_its_stop_acts(stop_package, engine):
    with zipfile.ZipFile(stop_package) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    drive = root.find("ssd:System/ssd:Elements/ssd:Component[@name='drive']", NS)
    pset = drive.find("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet", NS)
    [stops] = [p for p in pset.findall("ssv:Parameters/ssv:Parameter", NS) if p.get("name") == "slider.stops"]
    assert stops.find("ssv:Boolean", NS).get("value") == "true"
    record = ["drive::slider.F_stop", "drive::slider.x"]
    readback = ["drive::slider.stops", "drive::slider.x_max"]
    if engine == "libcosim":
        r = shared("libcosim", ssp=str(stop_package), step_from_ssp=True, record=record,
                   readback=readback).result()
    else:
        r = shared("ecos", ssp=str(stop_package), parameter_set="initialValues", record=record,
                   readback=readback).result()
    assert (r["readback:drive::slider.stops"], r["readback:drive::slider.x_max"]) == (1.0, 0.02)
    # The slider reaches the stop (RPSystem's first contact is at 0.27401 s) and is pushed back.
    touching = r["drive::slider.F_stop"] != 0.0
    first = float(r["time"][touching.argmax()])
    print(f"{engine}: first step with a stop force at {first:.4f} s; slider at most "
          f"{r['drive::slider.x'].max() * 1e3:.3f} mm")
    assert touching.any() and 0.2740 <= first <= 0.2745
    # The stop holds it (k_stop 1e6 N/m against the motor's push: about 1.3 mm in); free, the
    # slider would run on at 75 mm/s to about 72 mm by 1 s.
    assert r["drive::slider.x"].max() < 0.025
