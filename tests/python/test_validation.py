"""Static checks of the FMUs (the plant models and RPController) with FMPy's validator and the FMU
Manipulation Toolbox."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import zipfile

import pytest

from rp_helpers import PACKAGED as MODELS, model_description_xml

ANSI = re.compile(r"\x1b\[[0-9;]*m")


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validate(fmu_path, model):
    from fmpy.validation import validate_fmu

    problems = validate_fmu(fmu_path(model))
    for p in problems:
        print(f"{model}: {p}")
    assert problems == [], f"fmpy validate_fmu found {len(problems)} problem(s) in {model}.fmu: {problems}"


@pytest.mark.parametrize("model", MODELS)
def test_archive_layout(fmu_path, model):
    """modelDescription.xml at the root, the binary named after the modelIdentifier, and the
    identifier and model name what the project says they are."""
    path = fmu_path(model)
    with zipfile.ZipFile(path) as zf:
        names = zf.namelist()
        assert zf.testzip() is None
    assert "modelDescription.xml" in names
    assert f"binaries/linux64/{model}.so" in names, names
    assert not any(n.startswith(("/", "./")) or "\\" in n for n in names), names
    root = model_description_xml(path)
    assert root.get("fmiVersion") == "2.0"
    cs = root.find("CoSimulation")
    assert cs is not None, "no CoSimulation element"
    assert cs.get("modelIdentifier") == model
    assert re.fullmatch(r"\{?[0-9a-fA-F-]{32,36}\}?", root.get("guid", "")), root.get("guid")


def run_fmutool_check(path: str) -> tuple[int, str]:
    fmutool = os.path.join(os.path.dirname(sys.executable), "fmutool")
    proc = subprocess.run(
        [fmutool, "-input", path, "-check"],
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=300,
    )
    return proc.returncode, ANSI.sub("", proc.stdout + proc.stderr)


@pytest.mark.parametrize("model", MODELS)
def test_fmutool_check(fmu_path, model):
    """fmutool -check logs each violation at level ERROR (exit code 7 when it found any) and
    ends its two checkers with a compliance line each."""
    rc, out = run_fmutool_check(fmu_path(model))
    print(out)
    errors = [line for line in out.splitlines() if re.match(r"\s*(ERROR|CRITICAL)\b", line)]
    assert rc == 0, f"fmutool -check exited {rc} for {model}.fmu:\n" + "\n".join(errors or [out])
    assert errors == [], f"fmutool -check reported errors for {model}.fmu:\n" + "\n".join(errors)
    assert "This FMU seems to be compliant with FMI-2.0." in out, out
    assert "No semantic error against the FMI-2 standard." in out, out


def test_fmutool_check_detects_a_broken_fmu(fmu_path, tmp_path):
    """The check above can fail: an FMU whose output is missing from <Outputs> is rejected."""
    src = fmu_path("RPSystem")
    broken = tmp_path / "Broken.fmu"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(broken, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode("utf-8")
                text, n = re.subn(r"<Outputs>.*?</Outputs>", "", text, count=1, flags=re.S)
                assert n == 1, "no <Outputs> element to remove"
                data = text.encode("utf-8")
            zout.writestr(item, data)
    rc, out = run_fmutool_check(str(broken))
    assert rc == 7, f"fmutool -check exited {rc} on a broken FMU:\n{out}"
    assert "is not listed in <Outputs>" in out, out
