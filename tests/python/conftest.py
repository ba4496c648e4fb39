"""Fixtures of the acceptance tests. The FMUs come from the directory in RP_FMU_DIR (tests/run_all.sh
sets it to target/fmus after building them); a missing directory or FMU fails the tests, it never
skips them."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from rp_helpers import PACKAGED


def _fmu_dir() -> Path:
    value = os.environ.get("RP_FMU_DIR")
    if not value:
        pytest.fail(
            "RP_FMU_DIR is not set: build the FMUs (cargo run --release -p fmu-build -- build --out "
            "target/fmus) and set RP_FMU_DIR=$PWD/target/fmus, or run bash tests/run_all.sh",
            pytrace=False,
        )
    path = Path(value).resolve()
    if not path.is_dir():
        pytest.fail(f"RP_FMU_DIR={value} is not a directory", pytrace=False)
    missing = [m for m in PACKAGED if not (path / f"{m}.fmu").is_file()]
    if missing:
        pytest.fail(
            f"missing FMU(s) in RP_FMU_DIR={path}: {', '.join(m + '.fmu' for m in missing)}",
            pytrace=False,
        )
    return path


@pytest.fixture(scope="session")
def fmu_dir() -> Path:
    """The directory holding RPDrive.fmu, FlexibleArm.fmu and RPSystem.fmu."""
    return _fmu_dir()


@pytest.fixture(scope="session")
def fmu_path(fmu_dir):
    """fmu_path("RPSystem") -> absolute path of RPSystem.fmu (as str)."""

    def get(model: str) -> str:
        path = fmu_dir / f"{model}.fmu"
        if not path.is_file():
            pytest.fail(f"missing FMU: {path}", pytrace=False)
        return str(path)

    return get
