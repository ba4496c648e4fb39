"""The FMUs in two real co-simulation masters, libcosim (Open Simulation Platform) and ecos
(Vico), each in its own child process (cosim_engines.py), 1 s at a 1e-4 s step, direct start:

- RPSystem alone gives FMPy's result (simulate_fmu, co-simulation, same step, output every
  step) within 1e-6 relative on motor.speed at the same time points;
- RPDrive + FlexibleArm connected (slider.a -> base.a, arm.F_base -> slider.F_arm, the drive's
  slider.m_payload = the arm's arm.m_residual read from the FMU) give RPSystem's peak tip
  deflection |arm.w_tip| within 1 %;
- with ecos's proxyfmu, FlexibleArm runs in a process of its own, started by ecos on this host
  or by a `proxyfmu boot` service reached over TCP (here on the loopback address, which is
  exactly the set-up for another host), and the result is the same as in-process.
"""

from __future__ import annotations

import zipfile

import pytest

from cosim_engines import coupled_job, peak, reference, speed_error, start, system_job

FREQS = (30.0, 50.0)
ENGINES = ("libcosim", "ecos")


@pytest.fixture(scope="module")
def ref(fmu_dir):
    return reference(str(fmu_dir))


@pytest.fixture(scope="module")
def jobs(fmu_dir, ref):
    """Every run of the module, started together."""
    d = str(fmu_dir)
    m = ref["m_residual"]
    out = {}
    for engine in ENGINES:
        for f in FREQS:
            out[(engine, "system", f)] = system_job(d, engine, f)
            out[(engine, "coupled", f)] = coupled_job(d, engine, f, m)
    out["proxy"] = coupled_job(d, "ecos", 30.0, m, arm_uri=f"proxyfmu://localhost?file={d}/FlexibleArm.fmu")
    out["remote"] = coupled_job(d, "ecos", 30.0, m, arm_uri=f"proxyfmu://127.0.0.1:PORT?file={d}/FlexibleArm.fmu",
                                remote_arm=True)
    return out


def test_residual_mass_comes_from_the_fmu(ref):
    m = ref["m_residual"]
    print(f"arm.m_residual from FlexibleArm.fmu: {m!r} kg")
    # README: m_a - sum Gamma_i^2 = 0.1421 - (0.29516^2 + 0.16358^2 + 0.09591^2) = 0.0190 kg
    assert m == pytest.approx(0.0190, abs=5e-4)


@pytest.mark.parametrize("f", FREQS)
@pytest.mark.parametrize("engine", ENGINES)
def test_rpsystem_matches_fmpy(jobs, ref, engine, f):
    r = jobs[(engine, "system", f)].result()
    assert r["readback:sys::supply.f"] == f
    err = speed_error(r, "sys::motor.speed", ref[f])
    print(f"{engine} RPSystem {f} Hz: motor.speed differs from FMPy's by {err:.3g} of its peak "
          f"(final {r['sys::motor.speed'][-1]:.6f} rad/s, loop {r['wall']:.2f} s)")
    assert err <= 1e-6


@pytest.mark.parametrize("f", FREQS)
@pytest.mark.parametrize("engine", ENGINES)
def test_coupled_matches_rpsystem(jobs, ref, engine, f):
    r = jobs[(engine, "coupled", f)].result()
    assert r["readback:drive::supply.f"] == f
    assert r["readback:drive::slider.m_payload"] == ref["m_residual"]
    coupled, system = peak(r["arm::arm.w_tip"]), peak(ref[f]["arm.w_tip"])
    rel = coupled / system - 1
    print(f"{engine} RPDrive + FlexibleArm {f} Hz: peak |arm.w_tip| {coupled * 1e3:.4f} mm, "
          f"RPSystem {system * 1e3:.4f} mm ({rel:+.3%}); final speed {r['drive::motor.speed'][-1]:.5f} rad/s")
    assert abs(rel) <= 0.01
    # The coupled drive still reaches the synchronous speed 2 pi f / p.
    assert r["drive::motor.speed"][-1] == pytest.approx(2 * 3.141592653589793 * f / 4, rel=0.005)


def test_engines_agree_on_the_coupled_run(jobs):
    for f in FREQS:
        a = jobs[("libcosim", "coupled", f)].result()["arm::arm.w_tip"]
        b = jobs[("ecos", "coupled", f)].result()["arm::arm.w_tip"]
        print(f"{f} Hz: peak |w_tip| libcosim {peak(a) * 1e3:.6f} mm, ecos {peak(b) * 1e3:.6f} mm")
        assert peak(a) == pytest.approx(peak(b), rel=1e-6)


@pytest.mark.parametrize("how", ["proxy", "remote"])
def test_arm_in_another_process_gives_the_same_result(jobs, how):
    r = jobs[how].result()
    local = jobs[("ecos", "coupled", 30.0)].result()
    servers = [str(p) for p in r["proxy_processes"] if p]
    print(f"{how}: proxyfmu processes serving the arm: {servers}; FMU binaries in the master "
          f"process: {[str(m) for m in r['mapped_here'] if m]}")
    assert servers, "no proxyfmu process served FlexibleArm"
    assert "FlexibleArm" not in r["mapped_here"], "the arm's binary was loaded into the master"
    assert "RPDrive" in r["mapped_here"]
    assert r["readback:drive::slider.m_payload"] == local["readback:drive::slider.m_payload"]
    diff = max(abs(a - b) for a, b in zip(r["arm::arm.w_tip"], local["arm::arm.w_tip"]))
    print(f"{how}: peak |w_tip| {peak(r['arm::arm.w_tip']) * 1e3:.6f} mm, largest difference from "
          f"the in-process run {diff:.3g} m (loop {r['wall']:.2f} s against {local['wall']:.2f} s)")
    assert diff <= 1e-9 * peak(local["arm::arm.w_tip"])


@pytest.mark.parametrize("engine", ENGINES)
def test_a_crashing_engine_fails_its_own_run_with_its_output(fmu_dir, tmp_path, engine):
    """libcosim and ecos kill their process on an FMU whose binary is misnamed (here
    binaries/linux64/libRPDrive.so): the harness turns that into an AssertionError that carries
    the exit signal and the engine's output, and pytest goes on."""
    bad = tmp_path / "BadName.fmu"
    with zipfile.ZipFile(fmu_dir / "RPDrive.fmu") as zi, zipfile.ZipFile(bad, "w") as zo:
        for info in zi.infolist():
            zo.writestr(info.filename.replace("linux64/RPDrive.so", "linux64/libRPDrive.so"), zi.read(info))
    job = start(engine, models={"d": str(bad)}, record=["d::motor.speed"])
    with pytest.raises(AssertionError) as failure:
        job.result()
    message = str(failure.value)
    print(message[:400])
    assert "the child process ended with" in message
    assert "RPDrive" in message.split("its output:", 1)[1]
